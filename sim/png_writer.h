#pragma once
// A PNG encoder for the sequence writer, on libpng directly so that the
// row filter can be chosen: OpenCV's imwrite lets libpng try all five
// filters on every row, which costs about as much as the compression
// itself. One fixed filter (Up, by measurement in sequence_bench) cuts the
// encoding time by a quarter for colour and by two thirds for depth and
// labels, at similar or smaller sizes.
// Output is a standard PNG that any reader (OpenCV included) decodes
// bit-exactly.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace hallway {

enum class PngFilter { kNone, kSub, kUp, kAverage, kPaeth, kAdaptive };

struct PngOptions {
  // zlib level 0-9.
  int compression = 1;
  PngFilter filter = PngFilter::kUp;
  // zlib's Huffman-only strategy (no string matching): faster, larger files.
  bool huffman_only = false;
};

// Encodes CV_8UC3 (BGR), CV_8UC1 or CV_16UC1 into `out`.
void EncodePng(const cv::Mat& image, const PngOptions& options, std::vector<std::uint8_t>* out);
// Encodes and writes whole or not at all (WriteFileAtomically); throws
// OutputError naming the file when it cannot be written.
void WritePng(const std::filesystem::path& file, const cv::Mat& image, const PngOptions& options);

// cv::imwrite (any format OpenCV writes, by the file's extension: TIFF,
// figures as PNG), encoded in memory and written the same way: OutputError
// naming the file, never a partial file or the codec's warnings on stderr.
void WriteImage(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace hallway
