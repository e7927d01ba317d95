// Sequences that are complete or visibly not (issue 15): the writer refuses
// a folder that holds something and replaces only a sequence; the reader
// checks that the folder holds exactly the files of manifest.json, each of
// its size, and that a truth file is the frame asked for, of this sequence,
// with the star of its own PSM; a damaged image is one line naming its frame.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "engine/model/model_json.h"
#include "sim/png_writer.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"
#include "sim/truth_check.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;
using simtest::PsmRenderer;
using simtest::SmallCamera;
using simtest::TWorld;

class SimSequenceIntegrity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hallway_sim_integrity_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  SequenceRequest Request(int frames) const {
    SequenceRequest r;
    r.route = "1,0,3";
    r.rig.intrinsics = SmallCamera();
    r.trajectory.max_frames = frames;
    r.progress = false;
    return r;
  }
  // Writes a sequence of `frames` frames into `dir`.
  void Write(const fs::path& dir, int frames, bool replace = false) {
    SequenceRequest r = Request(frames);
    r.replace = replace;
    WriteSequence(world_, r, renderer_, dir);
  }
  // The message Open(dir) throws as an InputError ("" when it opens).
  static std::string OpenError(const fs::path& dir) {
    try {
      SequenceReader::Open(dir);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static std::string OutputErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const OutputError& e) {
      return e.what();
    }
    return "";
  }

  // The message of the InputError f() throws ("" when it throws none).
  static std::string InputErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  // Replaces truth/NNNNNN.json of `frame` with `doc` and records its new
  // size in the manifest, as a careful forger would (Open checks sizes).
  void ForgeTruth(const fs::path& dir, int frame, const Json& doc) const {
    const fs::path file = dir / "truth" / (FrameStem(frame) + ".json");
    WriteJsonFile(file, doc);
    Json m = ReadJsonFile(dir / "manifest.json");
    m["frame_bytes"]["truth"][static_cast<std::size_t>(frame)] = fs::file_size(file);
    WriteJsonFile(dir / "manifest.json", m);
  }
  // What the writer adds to the manifest: each truth file's digest.
  static void RecordTruthDigests(const fs::path& dir) {
    Json m = ReadJsonFile(dir / "manifest.json");
    Json digests = Json::array();
    for (int i = 0; i < m.at("frames").get<int>(); ++i) digests.push_back(ContentDigest(ReadTextFile(dir / "truth" / (FrameStem(i) + ".json"))));
    m["frame_digests"] = {{"truth", digests}};
    WriteJsonFile(dir / "manifest.json", m);
  }

  World world_ = TWorld();
  PsmRenderer renderer_{world_.truth, 2.5};
  fs::path dir_;
};

TEST_F(SimSequenceIntegrity, ManifestRecordsTheSizeOfEveryFile) {
  Write(dir_, 6);
  const Json m = ReadJsonFile(dir_ / "manifest.json");
  ASSERT_EQ(m.at("frame_bytes").at("rgb").size(), 6u);
  EXPECT_EQ(m.at("frame_bytes").at("truth")[5].get<std::uintmax_t>(), fs::file_size(dir_ / "truth" / "000005.json"));
  EXPECT_EQ(m.at("frame_bytes").at("depth_float")[0].get<std::uintmax_t>(), fs::file_size(dir_ / "depth" / "000000.tiff"));
  EXPECT_EQ(m.at("file_bytes").at("pose.txt").get<std::uintmax_t>(), fs::file_size(dir_ / "pose.txt"));
  EXPECT_EQ(OpenError(dir_), "");
  for (const auto& e : fs::recursive_directory_iterator(dir_)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST_F(SimSequenceIntegrity, MissingOrShortFramesReadAsIncomplete) {
  Write(dir_, 5);
  fs::remove(dir_ / "labels" / "000003.png");
  std::string e = OpenError(dir_);
  EXPECT_NE(e.find("incomplete sequence: labels/000003.png is missing"), std::string::npos) << e;

  Write(dir_, 5, /*replace=*/true);
  fs::resize_file(dir_ / "rgb" / "000004.png", fs::file_size(dir_ / "rgb" / "000004.png") / 2);
  e = OpenError(dir_);
  EXPECT_NE(e.find("incomplete sequence: rgb/000004.png has"), std::string::npos) << e;

  Write(dir_, 5, true);
  std::ofstream(dir_ / "truth" / "000002.json.tmp") << "{";
  e = OpenError(dir_);
  EXPECT_NE(e.find("incomplete sequence: \"truth/000002.json.tmp\" is an unfinished write"), std::string::npos) << e;

  // A render killed before its manifest: the pieces are there, the manifest is not.
  Write(dir_, 5, true);
  fs::remove(dir_ / "manifest.json");
  e = OpenError(dir_);
  EXPECT_NE(e.find("incomplete sequence: no manifest.json"), std::string::npos) << e;
}

TEST_F(SimSequenceIntegrity, AStrippedCopyIsReadWithoutWhatWasRemovedWhole) {
  Write(dir_, 4);
  for (const char* gone : {"depth", "labels", "truth", "world.json", "rgb.txt"}) fs::remove_all(dir_ / gone);
  const SequenceReader reader = SequenceReader::Open(dir_);
  EXPECT_EQ(reader.size(), 4);
  EXPECT_FALSE(reader.ReadTruth(2));
  EXPECT_TRUE(reader.ReadFrame(3).depth.empty());
  fs::remove(dir_ / "rgb" / "000001.png");  // rgb/ is never optional, nor a part of a folder
  const std::string e = OpenError(dir_);
  EXPECT_NE(e.find("incomplete sequence: rgb/000001.png is missing"), std::string::npos) << e;
  fs::remove_all(dir_ / "rgb");
  EXPECT_NE(OpenError(dir_).find("incomplete sequence: rgb/000000.png is missing"), std::string::npos) << OpenError(dir_);
}

TEST_F(SimSequenceIntegrity, StaleFramesOfAnotherSequenceAreRefused) {
  Write(dir_, 8);
  const fs::path other = dir_.string() + "_other";
  fs::remove_all(other);
  Write(other, 5);
  // The old way of rendering over a longer sequence: new frames and manifest, the old extra frames left.
  for (const char* sub : {"rgb", "depth", "labels", "truth"})
    for (const auto& e : fs::directory_iterator(other / sub)) fs::copy_file(e.path(), dir_ / sub / e.path().filename(), fs::copy_options::overwrite_existing);
  for (const char* f : {"manifest.json", "pose.txt", "groundtruth.txt", "rgb.txt", "depth.txt"})
    fs::copy_file(other / f, dir_ / f, fs::copy_options::overwrite_existing);
  const std::string e = OpenError(dir_);
  EXPECT_NE(e.find("inconsistent sequence: \"depth/000005.png\" is not in manifest.json"), std::string::npos) << e;
  fs::remove_all(other);
}

TEST_F(SimSequenceIntegrity, ATruthFileOfAnotherFrameIsRefused) {
  Write(dir_, 4);
  // Frames 1 and 2 swapped: sizes differ, so Open already refuses; make them the same size by
  // editing the manifest, as a careful forger would, and the frame index inside still tells.
  fs::rename(dir_ / "truth" / "000001.json", dir_ / "truth" / "tmp");
  fs::rename(dir_ / "truth" / "000002.json", dir_ / "truth" / "000001.json");
  fs::rename(dir_ / "truth" / "tmp", dir_ / "truth" / "000002.json");
  Json m = ReadJsonFile(dir_ / "manifest.json");
  std::swap(m["frame_bytes"]["truth"][1], m["frame_bytes"]["truth"][2]);
  WriteJsonFile(dir_ / "manifest.json", m);
  const SequenceReader reader = SequenceReader::Open(dir_);
  EXPECT_EQ(reader.ReadTruth(0)->frame, 0);
  try {
    reader.ReadTruth(1);
    ADD_FAILURE() << "frame 2's truth read as frame 1's";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000001.json: holds the truth of frame 2, not of frame 1"), std::string::npos) << e.what();
  }
}

TEST_F(SimSequenceIntegrity, EveryTruthFileOfAWrittenSequenceReads) {
  Write(dir_, 12);
  RecordTruthDigests(dir_);
  const SequenceReader reader = SequenceReader::Open(dir_);
  for (int i = 0; i < reader.size(); ++i) {
    const std::optional<FrameTruth> t = reader.ReadTruth(i);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->frame, i);
  }
}

TEST_F(SimSequenceIntegrity, ATruthFileWhoseAosContradictsItsPsmIsRefused) {
  // 44 frames: the first 43 see one beginning from one region, so their
  // stars are one star (the unnavigable marker no longer moves with the
  // robot, docs/aos.md step 8), and frame 43 is the first whose star differs.
  Write(dir_, 44);
  // The writer records each truth file's digest, which would refuse any
  // edit first; the star's own check is for a manifest without them.
  Json manifest = ReadJsonFile(dir_ / "manifest.json");
  ASSERT_EQ(manifest.at("frame_digests").at("truth").size(), 44u);
  manifest.erase("frame_digests");
  WriteJsonFile(dir_ / "manifest.json", manifest);
  const fs::path file = dir_ / "truth" / "000003.json";
  const Json good = ReadJsonFile(file);
  ASSERT_GE(good.at("aos").at("opportunities").size(), 2u);
  // A gateway moved by 0.2 m (still a valid star: the AOS reader passes it).
  Json doc = good;
  Json& x = doc["aos"]["opportunities"][1]["gateway"]["p1"][0];
  x = x.get<double>() + 0.2;
  ForgeTruth(dir_, 3, doc);
  std::string e = InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(3); });
  EXPECT_NE(e.find("000003.json: its aos contradicts its psm: at the frame's pose (pose.txt), in the PSM's star, opportunity"), std::string::npos) << e;
  EXPECT_NE(e.find("has another gateway end p1"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  // The star of another frame, one that differs (frame 0's is frame 3's
  // star: the same region).
  doc = good;
  const Json first = ReadJsonFile(dir_ / "truth" / "000000.json");
  EXPECT_TRUE(SameAos(AosFromJson(JsonReader(first.at("aos"), "aos")), AosFromJson(JsonReader(good.at("aos"), "aos"))));
  doc["aos"] = ReadJsonFile(dir_ / "truth" / "000043.json").at("aos");
  ASSERT_NE(doc["aos"], good["aos"]);
  ForgeTruth(dir_, 3, doc);
  e = InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(3); });
  EXPECT_NE(e.find("000003.json: its aos contradicts its psm"), std::string::npos) << e;
  // The AOS kept, the PSM's walls moved 0.5 m along their normals.
  doc = good;
  for (Json& wall : doc["psm"]["walls"]) {
    wall["d"] = wall["d"].get<double>() + 0.5;
    for (Json& segment : wall["segments"])
      for (Json& end : segment) {
        end["x"] = end["x"].get<double>() + 0.5 * wall["normal"][0].get<double>();
        end["y"] = end["y"].get<double>() + 0.5 * wall["normal"][1].get<double>();
      }
  }
  ForgeTruth(dir_, 3, doc);
  e = InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(3); });
  EXPECT_NE(e.find("000003.json: its aos contradicts its psm"), std::string::npos) << e;
  // The untouched file reads again.
  ForgeTruth(dir_, 3, good);
  EXPECT_EQ(InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(3); }), "");
}

TEST_F(SimSequenceIntegrity, ATruthFileOfAnotherSequenceIsRefused) {
  Write(dir_, 6);
  RecordTruthDigests(dir_);
  const fs::path other = dir_.string() + "_other";
  fs::remove_all(other);
  SequenceRequest r = Request(6);
  r.route = "2,0,3";  // the same world, another route: the same index, another frame
  WriteSequence(world_, r, renderer_, other);
  const Json foreign = ReadJsonFile(other / "truth" / "000004.json");
  fs::remove_all(other);
  // With the manifest's digests, the file is not the one recorded.
  ForgeTruth(dir_, 4, foreign);
  Json m = ReadJsonFile(dir_ / "manifest.json");
  std::string e = InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(4); });
  EXPECT_NE(e.find("000004.json: is not the file manifest.json recorded for frame 4 (its digest differs"), std::string::npos) << e;
  // Without digests (a manifest written before they were recorded), its star is not the one of its PSM at this frame's pose.
  m.erase("frame_digests");
  WriteJsonFile(dir_ / "manifest.json", m);
  e = InputErrorOf([&] { SequenceReader::Open(dir_).ReadTruth(4); });
  EXPECT_NE(e.find("000004.json: its aos contradicts its psm"), std::string::npos) << e;
}

TEST_F(SimSequenceIntegrity, TruthDigestsAreCheckedStrictly) {
  Write(dir_, 3);
  RecordTruthDigests(dir_);
  const Json good = ReadJsonFile(dir_ / "manifest.json");
  Json m = good;
  m["frame_digests"]["truth"].erase(2);
  WriteJsonFile(dir_ / "manifest.json", m);
  EXPECT_NE(OpenError(dir_).find("manifest.json: frame_digests.truth: lists 2 digests for 3 frames"), std::string::npos) << OpenError(dir_);
  m = good;
  m["frame_digests"]["truth"][1] = "not hex\nat all";
  WriteJsonFile(dir_ / "manifest.json", m);
  const std::string e = OpenError(dir_);
  EXPECT_NE(e.find("frame_digests.truth[1]: must be 16 lower-case hex digits (got \"not hex\\nat all\")"), std::string::npos) << e;
  m = good;
  m["frame_digests"]["rgb"] = Json::array();
  WriteJsonFile(dir_ / "manifest.json", m);
  EXPECT_NE(OpenError(dir_).find("frame_digests.rgb: unknown field"), std::string::npos) << OpenError(dir_);
  EXPECT_EQ(ContentDigest(""), "cbf29ce484222325");  // FNV-1a's offset basis
  EXPECT_EQ(ContentDigest("a"), "af63dc4c8601ec8c");
}

TEST_F(SimSequenceIntegrity, ADamagedImageIsOneLineNamingItsFrame) {
  Write(dir_, 5);
  // The same size, bytes changed inside the compressed data: Open's size check passes.
  const fs::path rgb = dir_ / "rgb" / "000002.png";
  std::string bytes = ReadTextFile(rgb);
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  std::ofstream(rgb, std::ios::binary) << bytes;
  const SequenceReader reader = SequenceReader::Open(dir_);
  std::string e = InputErrorOf([&] { reader.ReadRgb(2); });
  EXPECT_NE(e.find("000002.png: frame 2: cannot read the image: "), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  e = InputErrorOf([&] { reader.ReadFrame(2); });
  EXPECT_NE(e.find("000002.png: frame 2: cannot read the image: "), std::string::npos) << e;
  EXPECT_EQ(InputErrorOf([&] { reader.ReadRgb(1); }), "");

  // A dataset folder (no manifest, so no sizes): a cut PNG and a missing one.
  const fs::path data = dir_.string() + "_dataset";
  fs::remove_all(data);
  fs::create_directories(data / "rgb");
  for (const char* f : {"pose.txt", "camera.json"}) fs::copy_file(dir_ / f, data / f);
  for (int i = 0; i < 5; ++i) fs::copy_file(dir_ / "rgb" / (FrameStem(i) + ".png"), data / "rgb" / (FrameStem(i) + ".png"));
  fs::resize_file(data / "rgb" / "000003.png", fs::file_size(data / "rgb" / "000003.png") / 2);
  const SequenceReader dataset = SequenceReader::Open(data);
  e = InputErrorOf([&] { dataset.ReadRgb(3); });
  EXPECT_EQ(e, (data / "rgb" / "000003.png").string() + ": frame 3: cannot read the image: the file is cut short");
  fs::remove(data / "rgb" / "000004.png");
  e = InputErrorOf([&] { dataset.ReadRgb(4); });
  EXPECT_NE(e.find("000004.png: frame 4: cannot open file: "), std::string::npos) << e;
  fs::remove_all(data);
}

TEST_F(SimSequenceIntegrity, ManifestFieldsAreCheckedStrictly) {
  Write(dir_, 3);
  const Json good = ReadJsonFile(dir_ / "manifest.json");
  Json m = good;
  m["colour"] = "blue";
  WriteJsonFile(dir_ / "manifest.json", m);
  std::string e = OpenError(dir_);
  EXPECT_NE(e.find("manifest.json: colour: unknown field"), std::string::npos) << e;
  m = good;
  m["frames"] = 4294967296 + 3;  // used to wrap to 3
  WriteJsonFile(dir_ / "manifest.json", m);
  e = OpenError(dir_);
  EXPECT_NE(e.find("manifest.json: frames: must be an integer in [0, 10000000] (got 4294967299)"), std::string::npos) << e;
  // A sequence of an older hallway, written before the sizes were recorded.
  m = good;
  m.erase("file_bytes");
  m.erase("frame_bytes");
  WriteJsonFile(dir_ / "manifest.json", m);
  e = OpenError(dir_);
  EXPECT_NE(e.find("records no file sizes (written by an older hallway): render the sequence again"), std::string::npos) << e;
}

TEST_F(SimSequenceIntegrity, WriterRefusesAFolderThatHoldsSomethingUnlessReplacing) {
  Write(dir_, 6);
  std::string e = OutputErrorOf([&] { Write(dir_, 3); });
  EXPECT_NE(e.find("the folder is not empty"), std::string::npos) << e;
  EXPECT_NE(e.find("--force replaces the sequence in it"), std::string::npos) << e;
  // Replacing a longer sequence with a shorter one leaves none of its frames.
  Write(dir_, 3, /*replace=*/true);
  EXPECT_EQ(OpenError(dir_), "");
  EXPECT_EQ(SequenceReader::Open(dir_).size(), 3);
  EXPECT_FALSE(fs::exists(dir_ / "rgb" / "000005.png"));
  // A folder holding anything but a sequence is never cleared.
  std::ofstream(dir_ / "notes.txt") << "mine";
  e = OutputErrorOf([&] { Write(dir_, 3, true); });
  EXPECT_NE(e.find("holds \"notes.txt\", which is not part of a sequence"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir_ / "manifest.json"));
}

// WriteImage now encodes in memory and writes whole: the bytes are those
// cv::imwrite wrote before, so the sequences' TIFFs and figures are unchanged.
TEST_F(SimSequenceIntegrity, WriteImageGivesTheBytesOfImwrite) {
  fs::create_directories(dir_);
  cv::Mat depth(33, 47, CV_32FC1), colour(33, 47, CV_8UC3);
  cv::randu(depth, 0.0f, 20.0f);
  cv::randu(colour, 0, 255);
  for (const auto& [name, image] : {std::pair{"d.tiff", depth}, std::pair{"c.png", colour}}) {
    cv::imwrite((dir_ / (std::string("ref_") + name)).string(), image);
    WriteImage(dir_ / name, image);
    const auto slurp = [](const fs::path& p) {
      std::ifstream in(p, std::ios::binary);
      return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    EXPECT_EQ(slurp(dir_ / name), slurp(dir_ / (std::string("ref_") + name))) << name;
  }
}

TEST_F(SimSequenceIntegrity, AMissingFolderIsNamedAsSuch) {
  EXPECT_EQ(OpenError(dir_), dir_.string() + ": no such folder");
  std::ofstream(dir_.string() + "_file") << "x";
  EXPECT_EQ(OpenError(dir_.string() + "_file"), dir_.string() + "_file: not a folder");
  fs::remove(dir_.string() + "_file");
}

TEST_F(SimSequenceIntegrity, PoseTextIsReadStrictly) {
  EXPECT_EQ(ParsePoseText("# id x y theta\n0 1 2 0.5\n\n1 1.5 2 0.5\n", "pose.txt").size(), 2u);
  const auto error = [](const std::string& text) {
    try {
      ParsePoseText(text, "pose.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("0 0x10 0 0\n"), "pose.txt:1: \"0x10\" is not a finite number");
  EXPECT_EQ(error("0 1e309 0 0\n"), "pose.txt:1: \"1e309\" is not a finite number");
  EXPECT_EQ(error("0 1 2 3 4\n"), "pose.txt:1: expected 4 numbers, got more");
  EXPECT_EQ(error("# c\n4294967296 1 2 3\n"), "pose.txt:2: frame id must be an integer in [0, 2147483647]");
  EXPECT_EQ(error("0 1 2 nan\n"), "pose.txt:1: \"nan\" is not a finite number");
  EXPECT_EQ(error(std::string("0 1 2 \x01\n")), "pose.txt:1: \"\\x01\" is not a finite number");
  EXPECT_THROW(ParseTumText("0 0 0 0 0 0 0 2\n", "groundtruth.txt"), InputError);  // not a unit quaternion
}

}  // namespace
}  // namespace hallway
