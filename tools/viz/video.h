#pragma once
// Writing pictures as a video file through OpenCV's video writer (Debian's
// OpenCV 4.6 with its FFmpeg backend). ".mp4" is H.264 ("avc1", libx264,
// which browsers play), falling back to MPEG-4 part 2 ("mp4v") where H.264
// is missing; ".avi" is Motion JPEG. Every frame must have the first's size
// (even width and height for H.264).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace hallway::viz {

struct VideoInfo {
  int frames = 0;
  cv::Size size;
  double fps = 0.0;
  std::string fourcc;  // the codec written, e.g. "avc1"
};

// Writes frame(0) .. frame(count - 1) at `fps` frames a second. `progress`
// (may be empty) is called after each frame with the number written.
// Throws InputError for a bad count, fps or extension, OutputError when the
// file cannot be opened for writing.
VideoInfo WriteVideo(const std::filesystem::path& file, int count, double fps, const std::function<cv::Mat(int)>& frame,
                     const std::function<void(int)>& progress = {});

// The frames, size and rate of a video file as OpenCV's reader sees them
// (frames counted by decoding every one); nullopt when it cannot be opened.
std::optional<VideoInfo> ProbeVideo(const std::filesystem::path& file);

}  // namespace hallway::viz
