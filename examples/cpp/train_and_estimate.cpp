// Generates a small data set, writes and reads it back, trains a model
// (the quick grid), saves it, estimates the first frames, evaluates it,
// runs DA-TEST and a small reproduce.
// Writes DIR/model.gtm, DIR/images.raw (the estimated frames' pixels) and
// DIR/size.txt (their width and height) for estimate_only and estimate_png.
// Usage: train_and_estimate DIR
#include <cstdio>
#include <fstream>
#include <string>

#include <grasptune/grasptune.h>

namespace gt = grasptune::api;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  try {
    gt::GenerateSettings g;
    g.classes = {"PG", "WH"};
    g.azimuths_deg = {0};
    g.actions = 3;
    g.frames = 8;
    g.seed = 3;
    gt::WriteDataSet(dir + "/small.h5", gt::Generate(g));
    const gt::DataSet data = gt::ReadDataSet(dir + "/small.h5");
    std::printf("data set: %zu frames of %dx%d\n", data.size(), data.width(), data.height());

    gt::TrainSettings t;
    t.split_train = t.split_validation = t.split_test = 1;
    t.components = 8;
    t.quick = true;
    gt::Model model = gt::Train(data, t);
    model.Save(dir + "/model.gtm");

    const std::size_t n = 4, pixels = std::size_t(data.width()) * data.height();
    std::ofstream(dir + "/images.raw", std::ios::binary)
        .write(reinterpret_cast<const char*>(data.images()), std::streamsize(n * pixels));
    std::ofstream(dir + "/size.txt") << data.width() << " " << data.height() << "\n";
    const gt::EstimateResult e = gt::Model::Load(dir + "/model.gtm").Estimate(data.images(), n);
    for (int i = 0; i < e.size; ++i)
      std::printf("frame %d: %s view %g, %s %.4f (sd %.4f)\n", i, e.grasp_class[i].c_str(), e.view_azimuth_deg[i],
                  gt::JointNames()[0].c_str(), e.angles[i * gt::kNumAngles], e.angle_sd[i * gt::kNumAngles]);

    // The model on the test actions it recorded, as `grasptune eval`.
    const gt::EvaluationReport ev = gt::Evaluate(model, data);
    for (const gt::ExperimentGroup& group : ev.groups)
      std::printf("eval %s@%g: RMS %.3f over %d frames\n", group.grasp_class.c_str(), group.view_azimuth_deg,
                  group.rms, group.frames);

    const gt::ExperimentReport r = gt::RunExperiment(data, "DA-TEST", t);
    for (const gt::ExperimentGroup& group : r.groups)
      std::printf("%s %s@%g: RMS %.3f over %d frames, E_SEL %.1f%%\n", r.name.c_str(), group.grasp_class.c_str(),
                  group.view_azimuth_deg, group.rms, group.frames, group.esel_pct);
    // A small `grasptune reproduce`: the same files as the command writes.
    gt::ReproduceSettings rs;
    rs.out = dir + "/reproduce";
    rs.cache = dir + "/cache";
    rs.datasets = {"paper"};
    rs.methods = {"mean-pose"};
    rs.experiments = {"DA-TEST"};
    rs.views = {0};
    rs.actions = 6;
    rs.frames = 3;
    rs.split_train = 2;
    rs.split_validation = 1;
    rs.split_test = 3;
    rs.components = 4;
    rs.quick = true;
    rs.repeats = 1;
    const gt::ReproduceReport rr = gt::Reproduce(rs);
    std::printf("reproduce: wrote %zu files, computed %ld runs\n", rr.written.size(), rr.runs_computed);
    try {
      gt::ReadDataSet(dir + "/missing.h5");
      return 1;
    } catch (const gt::Error& error) {
      std::printf("expected error: %s\n", error.what());
    }
  } catch (const gt::Error& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}
