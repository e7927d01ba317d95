#pragma once
// A PNG decoder for the sequence reader, on libpng directly so that a
// damaged file is one InputError naming it and the reason ("the file is
// cut short", libpng's own reason for a corrupt one) instead of OpenCV's
// empty image and libpng's message printed on stderr beside ours. The
// result is what cv::imread gives for the same file and flags (tested).

#include <filesystem>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace hallway {

enum class PngMode {
  kColor,      // CV_8UC3, BGR: cv::IMREAD_COLOR (gray expanded, alpha dropped, 16 bits cut to 8)
  kUnchanged,  // the file's own depth (8 or 16 bits) and channels (BGR / BGRA order): cv::IMREAD_UNCHANGED
};

// The largest image decoded (pixels): beyond any camera we read, and it
// keeps a header's claim of 2^31 x 2^31 from asking for the memory.
inline constexpr long long kMaxPngPixels = 1LL << 28;

// Decodes the bytes of a PNG file; throws InputError(name, why) when they
// are not a whole, valid PNG.
cv::Mat DecodePng(std::string_view bytes, PngMode mode, const std::string& name);
// Reads and decodes `file` (InputError for a missing, unreadable or bad file).
cv::Mat ReadPngFile(const std::filesystem::path& file, PngMode mode);

}  // namespace hallway
