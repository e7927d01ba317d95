#include "sim/png_reader.h"

#include <cstring>

#include <png.h>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"

namespace hallway {
namespace {

// The bytes libpng reads from, and the reason of its first error.
struct Source {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t offset = 0;
  std::string why;
};

void ReadBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (n > s->size - s->offset) png_error(png, "the file is cut short");
  std::memcpy(out, s->data + s->offset, n);
  s->offset += n;
}

[[noreturn]] void OnError(png_structp png, png_const_charp message) {
  static_cast<Source*>(png_get_error_ptr(png))->why = message;
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}  // libpng recovers from what it warns about

// Decodes into *out; false with source->why on a libpng error. Holds no
// object with a destructor across setjmp (the image lives in the caller).
bool DecodeInto(Source* source, PngMode mode, cv::Mat* out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, source, OnError, OnWarning);
  HALLWAY_CHECK(png != nullptr) << "png_create_read_struct failed";
  png_infop info = png_create_info_struct(png);
  HALLWAY_CHECK(info != nullptr) << "png_create_info_struct failed";
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, source, ReadBytes);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  if (static_cast<long long>(width) * static_cast<long long>(height) > kMaxPngPixels)
    png_error(png, "larger than hallway reads (more than 2^28 pixels)");
  // zlib compresses at most about 1032:1, so a file holds at most about
  // 1032 times its size of image data: a header that claims more (a few
  // bytes asking for gigabytes) is refused before any memory is taken.
  const double raw_bytes = (static_cast<double>(png_get_rowbytes(png, info)) + 1.0) * static_cast<double>(height);
  if (raw_bytes > 1100.0 * static_cast<double>(source->size) + 65536.0) png_error(png, "the file is cut short (its header claims more pixels than its data can hold)");
  const int color = png_get_color_type(png, info), bits = png_get_bit_depth(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && bits < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  const bool gray = (color & PNG_COLOR_MASK_COLOR) == 0;
  if (mode == PngMode::kColor) {
    if (bits == 16) png_set_strip_16(png);
    png_set_strip_alpha(png);
    if (gray) png_set_gray_to_rgb(png);
    png_set_bgr(png);
  } else {
    if (bits == 16) png_set_swap(png);  // PNG is big-endian
    if (gray && (color & PNG_COLOR_MASK_ALPHA)) png_set_gray_to_rgb(png);  // gray + alpha reads as BGRA, as in OpenCV
    if (!gray || (color & PNG_COLOR_MASK_ALPHA)) png_set_bgr(png);
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U;
  out->create(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, channels));
  HALLWAY_CHECK(png_get_rowbytes(png, info) == out->cols * out->elemSize()) << "PNG row size";
  for (int pass = 0; pass < passes; ++pass)
    for (int r = 0; r < out->rows; ++r) png_read_row(png, out->ptr<png_byte>(r), nullptr);
  png_read_end(png, nullptr);  // the chunks after the image, up to IEND
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

cv::Mat DecodePng(std::string_view bytes, PngMode mode, const std::string& name) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    ThrowInputError(name, bytes.empty() ? "cannot read the image: the file is empty" : "cannot read the image: not a PNG file");
  Source source;
  source.data = reinterpret_cast<const unsigned char*>(bytes.data());
  source.size = bytes.size();
  cv::Mat image;
  if (!DecodeInto(&source, mode, &image)) ThrowInputError(name, "cannot read the image: " + OneLine(source.why, 120));
  return image;
}

cv::Mat ReadPngFile(const std::filesystem::path& file, PngMode mode) { return DecodePng(ReadTextFile(file), mode, file.string()); }

}  // namespace hallway
