// Viterbi selection over a whole action: known answers on small error tables.
#include "bank/sequence_decoding.h"

#include <gtest/gtest.h>

#include <limits>

#include "util/error.h"

namespace grasptune {
namespace {

std::vector<ModuleKey> Keys() {
  // PG at -20, 0, 20 (given out of azimuth order), WH at 0.
  return {{"PG", 0, 0}, {"PG", -20, 0}, {"WH", 0, 0}, {"PG", 20, 0}};
}

TEST(SequenceDecoding, OneClassForTheWholeActionWhereFramesDisagree) {
  // Frames 0-1 favour WH a little, frames 2-4 favour PG@0 strongly: frame by
  // frame the first two would select WH; over the action PG wins.
  Eigen::MatrixXd err(5, 4);
  err << 2.0, 9, 1.5, 9,  //
      2.0, 9, 1.5, 9,     //
      1.0, 9, 5.0, 9,     //
      1.0, 9, 5.0, 9,     //
      1.0, 9, 5.0, 9;
  const SequenceDecoding d = DecodeSequence(Keys(), err, SequenceOptions{1, 4});
  EXPECT_EQ(d.grasp_class, "PG");
  EXPECT_EQ(d.modules, std::vector<int>(5, 0));
  EXPECT_DOUBLE_EQ(d.cost, 7.0);
}

TEST(SequenceDecoding, TheViewMovesOnlyToANeighbourAndOnlyWhenItPays) {
  // PG errors by view (-20, 0, 20): the best view jumps from -20 to 20.
  Eigen::MatrixXd err(4, 4);
  // columns: PG@0, PG@-20, WH@0, PG@20
  err << 5, 0, 50, 9,  //
      6, 0, 50, 9,     //
      5, 9, 50, 0,     //
      5, 9, 50, 0;
  // Cheap steps: -20, -20, then two steps are needed to reach 20: via 0.
  SequenceDecoding cheap = DecodeSequence(Keys(), err, SequenceOptions{1, 0.5});
  EXPECT_EQ(cheap.grasp_class, "PG");
  EXPECT_EQ(cheap.modules, (std::vector<int>{1, 1, 0, 3}));  // -20, -20, 0, 20
  EXPECT_DOUBLE_EQ(cheap.cost, 0 + 0 + 0.5 + 5 + 0.5 + 0);
  // Expensive steps: the view stays; the cheapest single view is 0 (20)
  // (21) against -20 (18) and 20 (18): -20 wins the tie by coming first in azimuth.
  SequenceDecoding fixed = DecodeSequence(Keys(), err, SequenceOptions{1, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(fixed.modules, std::vector<int>(4, 1));
  EXPECT_DOUBLE_EQ(fixed.cost, 18);
}

TEST(SequenceDecoding, TheErrorScaleWeighsErrorsAgainstViewSteps) {
  Eigen::MatrixXd err(2, 4);
  err << 0, 4, 50, 50,  //
      4, 1, 50, 50;
  // Scale 1: a step (cost 1) and 1 of error beat 4 of error; scale 10: 0.4
  // of error beats a step and 0.1.
  EXPECT_EQ(DecodeSequence(Keys(), err, SequenceOptions{1, 1}).modules, (std::vector<int>{0, 1}));
  EXPECT_EQ(DecodeSequence(Keys(), err, SequenceOptions{10, 1}).modules, (std::vector<int>{0, 0}));
}

TEST(SequenceDecoding, BadInputIsAnError) {
  const Eigen::MatrixXd ok = Eigen::MatrixXd::Ones(3, 4);
  EXPECT_THROW(DecodeSequence(Keys(), Eigen::MatrixXd(0, 4), {}), Error);
  EXPECT_THROW(DecodeSequence(Keys(), Eigen::MatrixXd::Ones(3, 3), {}), Error);
  Eigen::MatrixXd nan = ok;
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DecodeSequence(Keys(), nan, {}), Error);
  EXPECT_THROW(DecodeSequence(Keys(), ok, SequenceOptions{0, 1}), Error);
  EXPECT_THROW(DecodeSequence(Keys(), ok, SequenceOptions{1, -1}), Error);
  EXPECT_NO_THROW(DecodeSequence(Keys(), ok, {}));
}

}  // namespace
}  // namespace grasptune
