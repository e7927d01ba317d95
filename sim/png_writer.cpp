#include "sim/png_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <opencv2/imgcodecs.hpp>
#include <png.h>

#include "engine/core/error.h"
#include "engine/core/file_write.h"

namespace hallway {
namespace {

int FilterFlags(PngFilter f) {
  switch (f) {
    case PngFilter::kNone: return PNG_FILTER_NONE;
    case PngFilter::kSub: return PNG_FILTER_SUB;
    case PngFilter::kUp: return PNG_FILTER_UP;
    case PngFilter::kAverage: return PNG_FILTER_AVG;
    case PngFilter::kPaeth: return PNG_FILTER_PAETH;
    case PngFilter::kAdaptive: return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_SUB;
}

void Append(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}
void Flush(png_structp) {}

[[noreturn]] void OnError(png_structp png, png_const_charp message) {
  auto* why = static_cast<std::string*>(png_get_error_ptr(png));
  *why = message;
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}

}  // namespace

void EncodePng(const cv::Mat& image, const PngOptions& options, std::vector<std::uint8_t>* out) {
  HALLWAY_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC1 || image.type() == CV_16UC1) << "EncodePng: unsupported type " << image.type();
  HALLWAY_CHECK(options.compression >= 0 && options.compression <= 9) << "EncodePng: compression " << options.compression;
  out->clear();
  std::string why;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &why, OnError, OnWarning);
  HALLWAY_CHECK(png != nullptr) << "png_create_write_struct failed";
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    HALLWAY_CHECK(false) << "libpng: " << why;
  }
  png_set_write_fn(png, out, Append, Flush);
  const int depth = image.depth() == CV_16U ? 16 : 8;
  const int color = image.channels() == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), depth, color, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.compression);
  if (options.huffman_only) png_set_compression_strategy(png, 2);  // Z_HUFFMAN_ONLY
  png_set_filter(png, PNG_FILTER_TYPE_BASE, FilterFlags(options.filter));
  png_write_info(png, info);
  if (image.channels() == 3) png_set_bgr(png);
  if (depth == 16) png_set_swap(png);  // PNG is big-endian; our samples are little-endian
  for (int r = 0; r < image.rows; ++r) png_write_row(png, const_cast<png_bytep>(image.ptr<png_byte>(r)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

void WriteImage(const std::filesystem::path& file, const cv::Mat& image) {
  // Encoded in memory (so that a full disk reaches us, not libtiff's or
  // libpng's own warnings on stderr), then written whole.
  std::vector<std::uint8_t> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(file.extension().string(), image, bytes);
  } catch (const cv::Exception& e) {
    ThrowOutputError(file, "cannot write: " + OneLine(e.err, 200));
  }
  if (!ok) ThrowOutputError(file, "cannot write: OpenCV cannot encode this image as " + Quoted(file.extension().string()));
  WriteFileAtomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void WritePng(const std::filesystem::path& file, const cv::Mat& image, const PngOptions& options) {
  std::vector<std::uint8_t> bytes;
  EncodePng(image, options, &bytes);
  WriteFileAtomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace hallway
