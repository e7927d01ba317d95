#include "tools/viz/video.h"

#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "engine/core/error.h"

namespace hallway::viz {

VideoInfo WriteVideo(const std::filesystem::path& file, int count, double fps, const std::function<cv::Mat(int)>& frame,
                     const std::function<void(int)>& progress) {
  if (count < 1) ThrowInputError(file.string(), "a video needs at least one frame");
  if (!(fps > 0 && fps <= 1000)) ThrowInputError(file.string(), "the frame rate must be in (0, 1000] (got " + FormatNumber(fps) + ")");
  const std::string ext = file.extension().string();
  std::vector<std::string> codecs;
  if (ext == ".mp4") codecs = {"avc1", "mp4v"};
  else if (ext == ".avi") codecs = {"MJPG"};
  else ThrowInputError(file.string(), "the video must be .mp4 or .avi");
  const cv::Mat first = frame(0);
  HALLWAY_CHECK(!first.empty() && first.type() == CV_8UC3) << "video frames are 8-bit BGR";
  if (!file.parent_path().empty()) CreateDirectories(file.parent_path());
  cv::VideoWriter writer;
  VideoInfo info{count, first.size(), fps, ""};
  for (const std::string& c : codecs) {
    if (writer.open(file.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]), fps, first.size())) {
      info.fourcc = c;
      break;
    }
  }
  if (!writer.isOpened()) ThrowOutputError(file, "OpenCV's FFmpeg writer cannot open it (codec " + codecs.front() + ")");
  for (int i = 0; i < count; ++i) {
    const cv::Mat m = i == 0 ? first : frame(i);
    HALLWAY_CHECK(m.size() == first.size() && m.type() == first.type()) << "frame " << i << " differs in size from the first";
    writer.write(m);
    if (progress) progress(i + 1);
  }
  writer.release();
  return info;
}

std::optional<VideoInfo> ProbeVideo(const std::filesystem::path& file) {
  cv::VideoCapture capture(file.string(), cv::CAP_FFMPEG);
  if (!capture.isOpened()) return std::nullopt;
  VideoInfo info;
  info.fps = capture.get(cv::CAP_PROP_FPS);
  const int code = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  for (int k = 0; k < 4; ++k) info.fourcc += static_cast<char>((code >> (8 * k)) & 0xff);
  cv::Mat m;
  while (capture.read(m)) {
    if (info.frames == 0) info.size = m.size();
    ++info.frames;
  }
  return info;
}

}  // namespace hallway::viz
