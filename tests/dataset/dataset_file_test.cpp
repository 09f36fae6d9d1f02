#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "dataset/dataset.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "test_paths.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

fs::path TempDir() {
  return test_support::TestTempDir();
}

// A small data set with every field filled with distinct, seeded values.
Dataset MakeDataset(size_t n, int w, int h, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Dataset d;
  d.width = w;
  d.height = h;
  d.class_names = {"PG", "WH"};
  for (const auto& name : AngleNames()) d.joint_names.emplace_back(name);
  d.generator_options_json = R"({"classes":["PG","WH"],"seed":7})";
  d.seed = 0xfedcba9876543210ull;
  d.version = "0.1.0-test";
  std::uniform_int_distribution<int> byte(0, 255);
  std::normal_distribution<float> angle(20, 30);
  for (size_t i = 0; i < n; ++i) {
    for (int p = 0; p < w * h; ++p) d.images.push_back(uint8_t(byte(rng)));
    for (int k = 0; k < kNumAngles; ++k) d.joints.push_back(angle(rng));
    d.grasp_class.push_back(int32_t(i % 2));
    d.action.push_back(int32_t(i / 7));
    d.frame.push_back(int32_t(i % 7));
    d.view_azimuth_deg.push_back(-80.0f + 20.0f * float(i % 9));
    d.view_elevation_deg.push_back(float(i % 3) * 10.0f - 10.0f);
  }
  return d;
}

void ExpectEqual(const Dataset& a, const Dataset& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.images, b.images);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.grasp_class, b.grasp_class);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.view_azimuth_deg, b.view_azimuth_deg);
  EXPECT_EQ(a.view_elevation_deg, b.view_elevation_deg);
  EXPECT_EQ(a.class_names, b.class_names);
  EXPECT_EQ(a.joint_names, b.joint_names);
  EXPECT_EQ(a.generator_options_json, b.generator_options_json);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.objects, b.objects);
  EXPECT_EQ(a.object_shape_names, b.object_shape_names);
}

// Per-action objects for MakeDataset's labels (2 classes x 3 actions).
void AddObjects(Dataset& d) {
  d.object_shape_names = {"sphere", "cylinder"};
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < 3; ++a) {
      ActionObject o;
      o.grasp_class = c;
      o.action = a;
      o.shape = c == 0 ? 1 : 0;
      o.size_mm = c == 0 ? 80.f : 67.f;
      o.length_mm = c == 0 ? 100.f : 0.f;
      o.center_mm = {1.5f * a - 20, 90.25f + c, -33.125f};
      o.axis = {0.6f, 0.f, 0.8f};
      d.objects.push_back(o);
    }
}

// Whether /usr/bin/python3 has h5py and numpy installed: located, not
// imported (an import takes 0.2 s, and each test runs in a process of its own).
bool HavePythonH5py() {
  static const bool have =
      fs::exists("/usr/bin/python3") &&
      std::system("/usr/bin/python3 -c 'import importlib.util as u, sys; "
                  "sys.exit(not (u.find_spec(\"h5py\") and u.find_spec(\"numpy\")))' 2>/dev/null") == 0;
  return have;
}

// Runs a python snippet with h5py imported as h5py and numpy as np.
int RunPython(const std::string& code) {
  const std::string cmd = "/usr/bin/python3 -c \"import h5py, numpy as np; " + code + "\" 2>/dev/null";
  return std::system(cmd.c_str());
}

using test_support::ErrorOf;

TEST(DatasetFile, RoundTripKeepsEveryField) {
  // 150 frames: two full 64-image chunks plus a partial edge chunk.
  Dataset d = MakeDataset(150, 9, 13, 3);
  fs::path path = TempDir() / "round.h5";
  WriteDataset(path, d);
  ExpectEqual(d, ReadDataset(path));
  fs::remove(path);
}

TEST(DatasetFile, ObjectsRoundTrip) {
  Dataset d = MakeDataset(42, 3, 4, 11);
  AddObjects(d);
  fs::path path = TempDir() / "objects.h5";
  WriteDataset(path, d);
  const Dataset r = ReadDataset(path);
  ExpectEqual(d, r);
  ASSERT_EQ(r.objects.size(), 6u);
  const ActionObject* o = r.FindObject(1, 2);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(r.object_shape_names[o->shape], "sphere");
  EXPECT_EQ(o->size_mm, 67.f);
  EXPECT_EQ(o->center_mm[0], -17.f);
  EXPECT_EQ(r.FindObject(2, 0), nullptr);
  fs::remove(path);
}

TEST(DatasetFile, FilesWithoutObjectsStillLoad) {
  // Files written before objects were stored have no object_* datasets.
  Dataset d = MakeDataset(10, 3, 4, 12);
  fs::path path = TempDir() / "old.h5";
  WriteDataset(path, d);
  const Dataset r = ReadDataset(path);
  EXPECT_TRUE(r.objects.empty());
  EXPECT_TRUE(r.object_shape_names.empty());
  EXPECT_EQ(r.FindObject(0, 0), nullptr);
  fs::remove(path);
}

TEST(DatasetFile, BadObjectsAreErrors) {
  Dataset d = MakeDataset(10, 3, 4, 13);
  AddObjects(d);
  d.objects[2].shape = 5;
  EXPECT_NE(ErrorOf([&] { d.Validate("x"); }).find("object 2 has shape 5"), std::string::npos);
  d.objects[2].shape = 0;
  d.objects[3].grasp_class = 7;
  EXPECT_NE(ErrorOf([&] { d.Validate("x"); }).find("object 3"), std::string::npos);
  d.objects[3].grasp_class = 1;
  d.objects[4].center_mm[1] = NAN;
  EXPECT_NE(ErrorOf([&] { d.Validate("x"); }).find("object 4"), std::string::npos);
}

TEST(DatasetFile, PartialObjectDatasetsAreNamed) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  Dataset d = MakeDataset(10, 3, 4, 14);
  AddObjects(d);
  fs::path path = TempDir() / "partial_objects.h5";
  WriteDataset(path, d);
  ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'r+'); del f['object_axis']"), 0);
  const std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("6 of the 7 object_* datasets"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, H5pyReadsTheObjects) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  Dataset d = MakeDataset(10, 3, 4, 15);
  AddObjects(d);
  fs::path path = TempDir() / "py_objects.h5";
  WriteDataset(path, d);
  EXPECT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'r'); "
                      "assert f['object_center_mm'].shape == (6, 3); "
                      "assert f['object_size_mm'][0] == 80; "
                      "assert list(f.attrs['object_shape_names']) in (['sphere', 'cylinder'], [b'sphere', b'cylinder'])"),
            0);
  fs::remove(path);
}

TEST(DatasetFile, LongLabelsUseChunkedStorageAndSurvive) {
  Dataset d = MakeDataset(5000, 2, 3, 4);
  fs::path path = TempDir() / "long.h5";
  WriteDataset(path, d);
  ExpectEqual(d, ReadDataset(path));
  fs::remove(path);
}

TEST(DatasetFile, SameDataGiveIdenticalBytes) {
  Dataset d = MakeDataset(70, 5, 4, 5);
  fs::path a = TempDir() / "a.h5", b = TempDir() / "b.h5";
  WriteDataset(a, d);
  sleep(1);  // a timestamp in the file would now differ
  WriteDataset(b, d);
  EXPECT_EQ(ReadFile(a, "a"), ReadFile(b, "b"));
  fs::remove(a);
  fs::remove(b);
}

TEST(DatasetFile, AnglesAccessorMatchesJoints) {
  Dataset d = MakeDataset(3, 2, 2, 6);
  JointAngles a = d.angles(2);
  for (int k = 0; k < kNumAngles; ++k) EXPECT_EQ(float(a[k]), d.joints[2 * kNumAngles + k]);
}

TEST(DatasetFile, H5pyReadsTheLayout) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  Dataset d = MakeDataset(20, 6, 8, 7);
  fs::path path = TempDir() / "py.h5";
  WriteDataset(path, d);
  std::string script =
      "import h5py, numpy as np, sys, json\n"
      "f = h5py.File(sys.argv[1], 'r')\n"
      "assert f['images'].dtype == np.uint8 and f['images'].shape == (20, 8, 6)\n"
      "assert f['joints'].dtype == np.float32 and f['joints'].shape == (20, 16)\n"
      "for k in ('grasp_class', 'action', 'frame'):\n"
      "    assert f[k].dtype == np.int32 and f[k].shape == (20,), k\n"
      "for k in ('view_azimuth_deg', 'view_elevation_deg'):\n"
      "    assert f[k].dtype == np.float32 and f[k].shape == (20,), k\n"
      "assert list(f.attrs['class_names']) == ['PG', 'WH']\n"
      "assert f.attrs['joint_names'][0] == 'thumb_cmc_flex' and len(f.attrs['joint_names']) == 16\n"
      "assert json.loads(f.attrs['generator_options'])['seed'] == 7\n"
      "assert int(f.attrs['seed']) == 0xfedcba9876543210\n"
      "assert f.attrs['grasptune_version'] == '0.1.0-test'\n"
      "assert int(f['frame'][8]) == 1 and int(f['grasp_class'][3]) == 1\n"
      "assert float(f['view_azimuth_deg'][1]) == -60.0\n"
      "assert int(f['images'][:].astype(np.int64).sum()) == int(sys.argv[2])\n";
  fs::path py = TempDir() / "check.py";
  std::ofstream(py) << script;
  long pixel_sum = 0;
  for (uint8_t v : d.images) pixel_sum += v;
  std::string cmd =
      "/usr/bin/python3 " + py.string() + " " + path.string() + " " + std::to_string(pixel_sum);
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  fs::remove(path);
  fs::remove(py);
}

// Files written by other tools: contiguous images, gzip with a partial edge
// chunk, and gzip+shuffle (HDF5's own pipeline).
TEST(DatasetFile, ReadsFilesFromH5py) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  const std::vector<std::string> layouts = {"", "chunks=(3, 5, 4), compression='gzip'",
                                            "chunks=(2, 5, 4), compression='gzip', shuffle=True"};
  for (const auto& layout : layouts) {
    fs::path path = TempDir() / "foreign.h5";
    const std::string kw = layout.empty() ? "" : ", " + layout;
    ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'w'); n = 7; "
                        "f.create_dataset('images', data=(np.arange(n * 20) % 251).astype(np.uint8)"
                        ".reshape(n, 5, 4)" + kw + "); "
                        "f['joints'] = np.ones((n, 16), np.float32); "
                        "f['grasp_class'] = np.zeros(n, np.int32); "
                        "f['action'] = np.zeros(n, np.int32); "
                        "f['frame'] = np.arange(n, dtype=np.int32); "
                        "f['view_azimuth_deg'] = np.zeros(n, np.float32); "
                        "f['view_elevation_deg'] = np.zeros(n, np.float32); "
                        "f.attrs['class_names'] = ['PG']; "
                        "f.attrs['joint_names'] = ['j%d' % i for i in range(16)]"),
              0);
    const Dataset d = ReadDataset(path);
    ASSERT_EQ(d.size(), 7u) << layout;
    ASSERT_EQ(d.width, 4);
    ASSERT_EQ(d.height, 5);
    for (size_t i = 0; i < d.images.size(); ++i)
      ASSERT_EQ(d.images[i], i % 251) << layout << " byte " << i;
    EXPECT_EQ(d.class_names, std::vector<std::string>{"PG"});
    fs::remove(path);
  }
}

// The labels as other tools may store them: other element types and byte
// orders, chunks of odd shapes with gzip and shuffle, chunks larger than the
// data (a resizable dataset). All are read by the
// reader's own placement and decoding (not H5Dread); compact storage is
// refused by name.
TEST(DatasetFile, ReadsLabelLayoutsFromH5py) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  const std::string common =
      "n = 7; f.create_dataset('images', data=np.zeros((n, 5, 4), np.uint8)); "
      "f['view_azimuth_deg'] = np.zeros(n, np.float32); f['view_elevation_deg'] = np.zeros(n, np.float32); "
      "f.attrs['class_names'] = ['PG']; f.attrs['joint_names'] = ['j%d' % i for i in range(16)]; "
      "j = (np.arange(n * 16) * 0.25).reshape(n, 16); ";
  const std::vector<std::string> layouts = {
      "f.create_dataset('joints', data=j.astype('>f8')); f['grasp_class'] = np.zeros(n, '>i8'); "
      "f['action'] = np.zeros(n, np.uint8); f['frame'] = np.arange(n, dtype='>u2')",
      "f.create_dataset('joints', data=j.astype(np.float32), chunks=(3, 5), compression='gzip', shuffle=True); "
      "f.create_dataset('grasp_class', data=np.zeros(n, np.int32), chunks=(2,), shuffle=True); "
      "f.create_dataset('action', data=np.zeros(n, np.int32), chunks=(4,), compression='gzip'); "
      "f.create_dataset('frame', data=np.arange(n, dtype=np.int32), chunks=(64,), maxshape=(None,))",
  };
  for (const auto& layout : layouts) {
    fs::path path = TempDir() / "labels.h5";
    ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'w'); " + common + layout), 0) << layout;
    const Dataset d = ReadDataset(path);
    ASSERT_EQ(d.size(), 7u) << layout;
    for (size_t i = 0; i < d.joints.size(); ++i) ASSERT_EQ(d.joints[i], 0.25f * float(i)) << layout << " joint " << i;
    for (size_t i = 0; i < d.size(); ++i) ASSERT_EQ(d.frame[i], int(i)) << layout;
    fs::remove(path);
  }
  fs::path path = TempDir() / "compact.h5";
  ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'w'); " + common +
                      "f['joints'] = j.astype(np.float32); f['grasp_class'] = np.zeros(n, np.int32); "
                      "f['action'] = np.zeros(n, np.int32); "
                      "sp = h5py.h5s.create_simple((n,)); pl = h5py.h5p.create(h5py.h5p.DATASET_CREATE); "
                      "pl.set_layout(h5py.h5d.COMPACT); "
                      "h5py.h5d.create(f.id, b'frame', h5py.h5t.STD_I32LE, sp, pl)"),
            0);
  const std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("'frame' uses compact storage"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, DamagedCompressedChunkIsAnError) {
  Dataset d = MakeDataset(130, 16, 16, 13);
  fs::path path = TempDir() / "damaged.h5";
  WriteDataset(path, d);
  // Flip bytes in the middle of the file, where the image chunks lie.
  std::string bytes = ReadFile(path, "file");
  for (size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i) bytes[i] = char(~bytes[i]);
  std::ofstream(path, std::ios::binary) << bytes;
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, MissingFileIsNamed) {
  std::string e = ErrorOf([] { ReadDataset("/nonexistent/x.h5"); });
  EXPECT_NE(e.find("/nonexistent/x.h5"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

TEST(DatasetFile, NonHdf5FileIsRejected) {
  fs::path path = TempDir() / "junk.h5";
  std::ofstream(path) << "this is not an HDF5 file";
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("not an HDF5 file"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
}

TEST(DatasetFile, TruncatedFileIsRejected) {
  Dataset d = MakeDataset(100, 16, 16, 8);
  fs::path path = TempDir() / "trunc.h5";
  WriteDataset(path, d);
  fs::resize_file(path, fs::file_size(path) / 2);
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, MissingDatasetIsNamed) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  fs::path path = TempDir() / "partial.h5";
  ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'w'); "
                         "f['images'] = np.zeros((2, 3, 4), np.uint8)"),
            0)
      << "needs /usr/bin/python3 with h5py";
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("'joints'"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, WrongShapeIsNamed) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  fs::path path = TempDir() / "shape.h5";
  ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'w'); "
                         "f['images'] = np.zeros((2, 3, 4), np.uint8); "
                         "f['joints'] = np.zeros((2, 15), np.float32)"),
            0);
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("'joints' has shape [2,15]"), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, NanJointsAreRejectedOnRead) {
  GT_REQUIRE(HavePythonH5py(), "/usr/bin/python3 with h5py not available");
  Dataset d = MakeDataset(4, 2, 2, 9);
  fs::path path = TempDir() / "nan.h5";
  WriteDataset(path, d);
  ASSERT_EQ(RunPython("f = h5py.File('" + path.string() + "', 'r+'); "
                         "f['joints'][1, 3] = np.nan"),
            0);
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
  EXPECT_NE(e.find("frame 1"), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, InconsistentDatasetIsNotWritten) {
  Dataset d = MakeDataset(4, 2, 2, 10);
  d.frame.pop_back();
  fs::path path = TempDir() / "bad.h5";
  std::string e = ErrorOf([&] { WriteDataset(path, d); });
  EXPECT_NE(e.find("'frame'"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(path));
}

TEST(DatasetFile, MissingDirectoryIsNamed) {
  Dataset d = MakeDataset(4, 2, 2, 11);
  std::string e = ErrorOf([&] { WriteDataset("/nonexistent_dir/out.h5", d); });
  EXPECT_NE(e.find("/nonexistent_dir/out.h5"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists("/nonexistent_dir"));
}

TEST(DatasetFile, ReadOnlyDirectoryLeavesNoFile) {
  Dataset d = MakeDataset(4, 2, 2, 11);
  fs::path ro = TempDir() / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(ro.c_str(), W_OK) == 0) {
    fs::permissions(ro, fs::perms::owner_all);
    GTEST_SKIP() << "running as root: permissions ignored";
  }
  std::string e = ErrorOf([&] { WriteDataset(ro / "out.h5", d); });
  EXPECT_FALSE(e.empty());
  EXPECT_TRUE(fs::is_empty(ro));
  fs::permissions(ro, fs::perms::owner_all);
}

TEST(DatasetFile, WriteFailureMidwayLeavesNoTemporary) {
  // The target is an existing directory: the rename cannot succeed.
  Dataset d = MakeDataset(4, 2, 2, 12);
  fs::path dir = TempDir() / "clash";
  fs::create_directories(dir / "out.h5");
  EXPECT_THROW(WriteDataset(dir / "out.h5", d), Error);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "out.h5") << "left behind: " << entry.path();
}

// Removes the scratch directory when all tests are done.
class CleanUp : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(TempDir(), ec);
  }
};
const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new CleanUp);

}  // namespace
}  // namespace grasptune

namespace grasptune {
namespace {

// The offset of the first global heap collection (signature "GCOL", version 1).
size_t FirstCollection(const std::string& bytes) {
  return bytes.find(std::string("GCOL\x01\0\0\0", 8));
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void Spit(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// The error ReadDataset gives for fuzz/known-crashes/<name>, which must exist
// and be named in the message (empty if no error: the test then fails).
std::string KnownCrashError(const std::string& name) {
  const fs::path path = fs::path(GRASPTUNE_SOURCE_DIR) / "fuzz/known-crashes" / name;
  EXPECT_TRUE(fs::exists(path)) << path;
  const std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  return e;
}

TEST(DatasetFile, FuzzedGlobalHeapIsAnErrorNotACrash) {
  // Found by fuzz_hdf5: a string's global heap object claims about 2^64
  // bytes; libhdf5 1.10 copied that many inside H5Aread.
  const std::string e = KnownCrashError("hdf5-vlen-string-global-heap.h5");
  EXPECT_NE(e.find("global heap object"), std::string::npos) << e;
}

TEST(DatasetFile, FuzzedZeroSizeFreeSpaceIsAnErrorNotAHang) {
  // Found by fuzz_hdf5 once the first was guarded: a free-space object of
  // size 0 in the global heap, on which libhdf5's walk of the collection
  // never advances (H5HG_read never returned).
  const std::string e = KnownCrashError("hdf5-global-heap-zero-free-space.h5");
  EXPECT_NE(e.find("shorter than its own header"), std::string::npos) << e;
}

TEST(DatasetFile, FuzzedReferenceToAMissingHeapObjectIsAnError) {
  // Found by fuzz_hdf5 next: sound collections, but a string's reference
  // names an object that is not there; libhdf5 followed it (SEGV in H5HG_read).
  KnownCrashError("hdf5-vlen-reference-to-missing-object.h5");
  // (Since chunks never written are refused, this file fails on its images first.)
}

TEST(DatasetFile, FuzzedHeapObjectSizeIsAnErrorNotAnOverrun) {
  // Found by fuzz_hdf5 with all three guards above in place: collections
  // and references that pass the checks, yet libhdf5's own read of the
  // string object copied about 2^64 bytes (memcpy-param-overlap in
  // H5HG_read). Since then libhdf5 never follows a string reference: the
  // strings come from the checked copy of the heap.
  KnownCrashError("hdf5-vlen-string-huge-object-size.h5");
}

TEST(DatasetFile, FuzzedMillionsOfChunksIsAnErrorNotAnOutOfMemory) {
  // Found by fuzz_hdf5: an image dataset whose chunk shape makes millions of
  // chunks; libhdf5's H5Dread allocated gigabytes of bookkeeping for them.
  const std::string e = KnownCrashError("hdf5-millions-of-chunks.h5");
  EXPECT_NE(e.find("chunks"), std::string::npos) << e;
}

TEST(DatasetFile, FuzzedHugeMetadataSizeIsAnError) {
  // Found by fuzz_hdf5: a metadata entry claiming about 2^51 bytes, which
  // libhdf5's cache tries to allocate (H5C_protect). malloc refuses it and
  // libhdf5 fails; the reader must turn that into an error naming the file.
  KnownCrashError("hdf5-metadata-claims-2-pow-51-bytes.h5");
}

TEST(DatasetFile, FuzzedChunkShapeIsAnErrorNotAnOverrun) {
  // Found by fuzz_hdf5: image chunks declared (9, 12300, 16) for images of
  // (9, 12, 16); libhdf5's H5Dread copied past its buffer (SEGV in
  // H5VM_memcpyvv). Since then no dataset is read with H5Dread.
  KnownCrashError("hdf5-chunk-larger-than-stored.h5");
}

TEST(DatasetFile, FuzzedObjectHeaderCrashIsContained) {
  // Found by fuzz_hdf5 once no data were read with H5Dread: a damaged object
  // header message on which libhdf5's H5Aexists reads past its buffer. That
  // is libhdf5's own metadata parsing, which a caller cannot check first, so
  // the read is tried in a child process: the crash is the child's, and the
  // caller gets an error naming the file.
  KnownCrashError("hdf5-object-header-overrun.h5");
}

TEST(DatasetFile, FuzzedShapeBeyondTheFileSizeIsAnErrorNotAnAllocation) {
  // Found by fuzz_hdf5 in grasptune's own code: a shape claiming 7 GB of
  // images in a file of 16 kB; the reader allocated them before reading.
  const std::string e = KnownCrashError("hdf5-shape-beyond-file-size.h5");
  EXPECT_NE(e.find("more than a file of"), std::string::npos) << e;
}

TEST(DatasetFile, FuzzedImageHeightBeyondAnIntIsAnErrorNotAnAllocation) {
  // Found by fuzz_hdf5 in grasptune's own code: images of 9 x (2^48 + 12) x
  // 16; the height, cast to int, was 12, so the size check passed and the
  // read allocated 2^52 bytes. The check now takes the shape as stored.
  const std::string e = KnownCrashError("hdf5-image-height-beyond-int.h5");
  EXPECT_NE(e.find("more than a file of"), std::string::npos) << e;
}

TEST(DatasetFile, EveryKnownCrashIsAnErrorNamingTheFile) {
  // Under ASan (make test-sanitize) this also shows that the crashes inside
  // libhdf5 stay in ReadDataset's child process.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(GRASPTUNE_SOURCE_DIR) / "fuzz/known-crashes")) {
    if (entry.path().extension() != ".h5") continue;
    ++files;
    const std::string e = ErrorOf([&] { ReadDataset(entry.path()); });
    EXPECT_NE(e.find(entry.path().string()), std::string::npos) << entry.path() << ": " << e;
  }
  EXPECT_GE(files, 8);
}

TEST(DatasetFile, StringReferencesMustMatchTheirHeapObjects) {
  // A valid file whose first string's heap object is made longer than the
  // length its reference records (still inside the collection): libhdf5
  // would copy the longer object into the shorter buffer.
  const fs::path path = TempDir() / "refs.h5";
  WriteDataset(path, MakeDataset(4, 8, 8, 5));
  std::string bytes = Slurp(path);
  const size_t gcol = FirstCollection(bytes);
  ASSERT_NE(gcol, std::string::npos);
  // The first object whose padding has room for one more byte.
  size_t object = gcol + 16;
  for (;;) {
    const unsigned index = uint8_t(bytes[object]) | unsigned(uint8_t(bytes[object + 1])) << 8;
    const unsigned size = uint8_t(bytes[object + 8]);  // names are short: one byte of the u64
    ASSERT_NE(index, 0u) << "no string object of a suitable length";
    if (size % 8 != 0 && size % 8 != 7) break;
    object += 16 + (size + 7) / 8 * 8;
  }
  bytes[object + 8] = char(uint8_t(bytes[object + 8]) + 1);
  Spit(path, bytes);
  const std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("has length"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  fs::remove(path);
}

TEST(DatasetFile, DamagedGlobalHeapSizesAreErrors) {
  const fs::path path = TempDir() / "heap.h5";
  WriteDataset(path, MakeDataset(4, 8, 8, 3));
  const std::string good = Slurp(path);
  const size_t gcol = FirstCollection(good);
  ASSERT_NE(gcol, std::string::npos) << "a data set keeps its strings in a global heap";
  ASSERT_NO_THROW(ReadDataset(path));

  // The first object's size (bytes 8..15 of its header) far beyond its collection.
  std::string bad = good;
  const size_t object = gcol + 16;
  ASSERT_EQ(bad[object], 1);  // object index 1
  for (int i = 0; i < 8; ++i) bad[object + 8 + size_t(i)] = char(0x7f);
  Spit(path, bad);
  std::string e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("global heap object 1"), std::string::npos) << e;
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;

  // The collection itself claiming more bytes than the file has.
  bad = good;
  for (int i = 0; i < 8; ++i) bad[gcol + 8 + size_t(i)] = char(i == 5 ? 1 : 0);  // 2^40 bytes
  Spit(path, bad);
  e = ErrorOf([&] { ReadDataset(path); });
  EXPECT_NE(e.find("beyond the file's end"), std::string::npos) << e;
  fs::remove(path);
}

}  // namespace
}  // namespace grasptune

namespace grasptune {
namespace {
TEST(FuzzSeeds, DataSetSeedsLoad) {  // see FuzzSeeds.ModelSeedsLoad in tests/bank
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(GRASPTUNE_SOURCE_DIR) / "fuzz/corpus/hdf5")) {
    ++seeds;
    EXPECT_NO_THROW(ReadDataset(entry.path())) << entry.path();
  }
  EXPECT_GE(seeds, 1);
}
}  // namespace
}  // namespace grasptune
