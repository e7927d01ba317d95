// sim/png_reader: the same pixels as cv::imread for every kind of PNG the
// readers meet (ours: 8-bit BGR, 16-bit gray; a dataset's: gray, palette,
// alpha, 16-bit colour), and one InputError line for a damaged file.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "engine/core/error.h"
#include "sim/png_reader.h"
#include "sim/png_writer.h"

namespace hallway {
namespace {

std::string Encode(const cv::Mat& m, const std::vector<int>& params = {}) {
  std::vector<std::uint8_t> buf;
  EXPECT_TRUE(cv::imencode(".png", m, buf, params));
  return {buf.begin(), buf.end()};
}

void ExpectSameAsImread(const std::string& png, const std::string& what) {
  const cv::Mat bytes(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data()));
  for (const auto& [mode, flags] : {std::pair{PngMode::kColor, cv::IMREAD_COLOR}, std::pair{PngMode::kUnchanged, cv::IMREAD_UNCHANGED}}) {
    const cv::Mat want = cv::imdecode(bytes, flags);
    const cv::Mat got = DecodePng(png, mode, what);
    ASSERT_EQ(got.type(), want.type()) << what << " flags " << flags;
    ASSERT_EQ(got.size(), want.size()) << what;
    EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0) << what << " flags " << flags;
  }
}

cv::Mat Random(int type, unsigned seed) {
  cv::Mat m(37, 53, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return m;
}

TEST(SimPngReader, DecodesLikeImread) {
  // What the sequence writer writes (our encoder) ...
  for (const auto& [type, name] : {std::pair{CV_8UC3, "bgr"}, std::pair{CV_16UC1, "depth16"}, std::pair{CV_8UC1, "gray"}}) {
    std::vector<std::uint8_t> buf;
    EncodePng(Random(type, 7), {}, &buf);
    ExpectSameAsImread(std::string(buf.begin(), buf.end()), std::string("own ") + name);
  }
  // ... and what OpenCV writes, including alpha and 16-bit colour.
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4})
    ExpectSameAsImread(Encode(Random(type, 11)), "opencv type " + std::to_string(type));
  // Palette, 1-bit and gray + alpha images are not written by OpenCV; a
  // bilevel 8-bit image (IMWRITE_PNG_BILEVEL) is packed to 1 bit per pixel.
  cv::Mat bilevel = Random(CV_8UC1, 3) > 128;
  ExpectSameAsImread(Encode(bilevel, {cv::IMWRITE_PNG_BILEVEL, 1}), "bilevel");
}

// `png` with its IHDR's width and height replaced (and the chunk's CRC
// recomputed, so that the header is valid).
std::string WithSize(std::string png, std::uint32_t width, std::uint32_t height) {
  const auto put = [&](std::size_t at, std::uint32_t v) {
    for (int b = 0; b < 4; ++b) png[at + static_cast<std::size_t>(b)] = static_cast<char>((v >> (24 - 8 * b)) & 0xff);
  };
  put(16, width);
  put(20, height);
  std::uint32_t crc = 0xffffffffu;  // CRC-32 of the chunk type and data (bytes 12 .. 29)
  for (std::size_t i = 12; i < 29; ++i) {
    crc ^= static_cast<unsigned char>(png[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  put(29, crc ^ 0xffffffffu);
  return png;
}

TEST(SimPngReader, ADamagedFileIsOneLine) {
  std::vector<std::uint8_t> buf;
  EncodePng(Random(CV_8UC3, 5), {}, &buf);
  const std::string png(buf.begin(), buf.end());
  const auto error = [](const std::string& bytes) {
    try {
      DecodePng(bytes, PngMode::kColor, "x.png");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  EXPECT_EQ(error(png.substr(0, png.size() / 2)), "x.png: cannot read the image: the file is cut short");
  EXPECT_EQ(error(png.substr(0, png.size() - 6)), "x.png: cannot read the image: the file is cut short");  // IEND cut
  EXPECT_EQ(error(""), "x.png: cannot read the image: the file is empty");
  EXPECT_EQ(error("GIF89a and more bytes"), "x.png: cannot read the image: not a PNG file");
  std::string flipped = png;
  for (std::size_t i = png.size() / 2; i < png.size() / 2 + 32; ++i) flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
  const std::string e = error(flipped);
  EXPECT_EQ(e.rfind("x.png: cannot read the image: ", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // A valid header that claims 16384 x 16384 pixels (768 MB) over a few
  // kB of data asks for no memory; one of 2^30 x 2^30 neither.
  EXPECT_EQ(error(WithSize(png, 16384, 16384)), "x.png: cannot read the image: the file is cut short (its header claims more pixels than its data can hold)");
  EXPECT_EQ(error(WithSize(png, 1 << 30, 1 << 30)).rfind("x.png: cannot read the image: ", 0), 0u) << error(WithSize(png, 1 << 30, 1 << 30));
  EXPECT_EQ(error(png), "read");
}

TEST(SimPngReader, AMissingFileIsNamed) {
  const auto file = std::filesystem::temp_directory_path() / ("hallway_no_such_" + std::to_string(::getpid()) + ".png");
  try {
    ReadPngFile(file, PngMode::kColor);
    ADD_FAILURE() << "read a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": cannot open file: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace hallway
