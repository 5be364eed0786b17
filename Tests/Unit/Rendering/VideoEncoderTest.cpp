/**
 * @file VideoEncoderTest.cpp
 *
 * The H.264 writer: a video decodes (FFmpeg's libraries) with the frames, size and rate it was
 * written with and what was drawn in them; its index comes before the media data unless fast
 * start is off; the preset, tune and CRF reach x264; a writer given up leaves nothing behind; bad
 * paths, sizes and settings are refused.
 */

#include "Rendering/VideoEncoder.h"
#include "Unit/TemporaryFolder.h"
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <opencv2/imgproc.hpp>
extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace
{
  /** Frame i: grey with a red square moving to the right. */
  cv::Mat frame(int i)
  {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    cv::rectangle(image, cv::Rect(10 + 4 * i, 80, 60, 60), cv::Scalar(30, 30, 220), cv::FILLED);
    return image;
  }

  /** A video decoded whole: its size, its stream's frame rate and its frames in BGR. */
  struct DecodedVideo
  {
    int width = 0, height = 0;
    double fps = 0.0;
    std::vector<cv::Mat> frames;
  };

  DecodedVideo decode(const std::string& path)
  {
    DecodedVideo video;
    AVFormatContext* format = nullptr;
    if(avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0)
      return video;
    avformat_find_stream_info(format, nullptr);
    const AVCodec* decoder = nullptr;
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    AVCodecContext* context = index >= 0 ? avcodec_alloc_context3(decoder) : nullptr;
    if(context && avcodec_parameters_to_context(context, format->streams[index]->codecpar) >= 0 && avcodec_open2(context, decoder, nullptr) >= 0)
    {
      video.width = context->width;
      video.height = context->height;
      video.fps = av_q2d(format->streams[index]->avg_frame_rate);
      AVPacket* packet = av_packet_alloc();
      AVFrame* picture = av_frame_alloc();
      SwsContext* converter = sws_getContext(video.width, video.height, context->pix_fmt, video.width, video.height, AV_PIX_FMT_BGR24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      const auto receive = [&] {
        while(avcodec_receive_frame(context, picture) >= 0)
        {
          cv::Mat image(video.height, video.width, CV_8UC3);
          std::uint8_t* target[1] = {image.data};
          const int stride[1] = {static_cast<int>(image.step[0])};
          sws_scale(converter, picture->data, picture->linesize, 0, video.height, target, stride);
          video.frames.push_back(image);
        }
      };
      while(av_read_frame(format, packet) >= 0)
      {
        if(packet->stream_index == index && avcodec_send_packet(context, packet) >= 0)
          receive();
        av_packet_unref(packet);
      }
      avcodec_send_packet(context, nullptr);
      receive();
      sws_freeContext(converter);
      av_frame_free(&picture);
      av_packet_free(&packet);
    }
    avcodec_free_context(&context);
    avformat_close_input(&format);
    return video;
  }

  /** The types of an MP4's top-level boxes, in file order. */
  std::vector<std::string> boxes(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> types;
    unsigned char header[8];
    for(std::uint64_t offset = 0; types.size() < 8 && in.seekg(static_cast<std::streamoff>(offset)) && in.read(reinterpret_cast<char*>(header), 8);)
    {
      types.emplace_back(reinterpret_cast<const char*>(header + 4), 4);
      const std::uint64_t size = (std::uint64_t(header[0]) << 24) | (std::uint64_t(header[1]) << 16) | (std::uint64_t(header[2]) << 8) | header[3];
      if(size < 8)
        break;
      offset += size;
    }
    return types;
  }

  /** The settings x264 writes into the stream ("... crf=23.0 ..."), from the file's bytes. */
  std::string x264Settings(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t start = bytes.find("options: ");
    return start == std::string::npos ? "" : bytes.substr(start, bytes.find('\0', start) - start);
  }

  std::string encoded(const std::string& path, const VideoEncoding& encoding, int frames = 10)
  {
    VideoEncoder encoder(path, 30.0, 320, 240, encoding);
    for(int i = 0; i < frames; ++i)
      encoder.push(frame(i));
    encoder.finish();
    return path;
  }
}

TEST(VideoEncoderTest, AVideoDecodesWithItsFramesSizeRateAndContent)
{
  const TemporaryFolder folder;
  const std::string path = (folder.root() / "video.mp4").string();
  {
    VideoEncoder encoder(path, 30.0, 320, 240);
    EXPECT_FALSE(std::filesystem::exists(path)) << "written under a temporary name first";
    for(int i = 0; i < 45; ++i)
      encoder.push(frame(i));
    encoder.finish();
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  const std::vector<std::string> types = boxes(path);
  ASSERT_GE(types.size(), 3u);
  EXPECT_EQ(types[0], "ftyp");
  EXPECT_EQ(types[1], "moov") << "the index comes first by default";
  EXPECT_NE(std::find(types.begin(), types.end(), "mdat"), types.end());
  const DecodedVideo video = decode(path);
  EXPECT_EQ(video.width, 320);
  EXPECT_EQ(video.height, 240);
  EXPECT_NEAR(video.fps, 30.0, 0.01);
  ASSERT_EQ(video.frames.size(), 45u);
  for(int i = 0; i < 45; ++i)
  {
    // The square's centre is red, the corner grey.
    const cv::Vec3b centre = video.frames[i].at<cv::Vec3b>(110, 40 + 4 * i), corner = video.frames[i].at<cv::Vec3b>(220, 300);
    EXPECT_GT(centre[2], 150) << "frame " << i;
    EXPECT_LT(centre[1], 90) << "frame " << i;
    EXPECT_NEAR(corner[1], 90, 12) << "frame " << i;
  }
}

TEST(VideoEncoderTest, ThePresetTuneAndRateFactorReachX264)
{
  const TemporaryFolder folder;
  VideoEncoding fast;
  fast.preset = "ultrafast";
  fast.crf = 30.0;
  const std::string fastSettings = x264Settings(encoded((folder.root() / "fast.mp4").string(), fast));
  EXPECT_NE(fastSettings.find(" crf=30.0 "), std::string::npos) << fastSettings;
  EXPECT_NE(fastSettings.find(" subme=0 "), std::string::npos) << "ultrafast: " << fastSettings;
  VideoEncoding animation;
  animation.preset = "medium";
  animation.tune = "animation";
  animation.crf = 18.5;
  const std::string animationSettings = x264Settings(encoded((folder.root() / "animation.mp4").string(), animation));
  EXPECT_NE(animationSettings.find(" crf=18.5 "), std::string::npos) << animationSettings;
  EXPECT_NE(animationSettings.find(" subme=7 "), std::string::npos) << "medium: " << animationSettings;
  EXPECT_NE(animationSettings.find(" deblock=1:1:1 "), std::string::npos) << "tune animation: " << animationSettings;
  // A lower rate factor keeps more: a larger file.
  VideoEncoding fine = fast;
  fine.crf = 10.0;
  EXPECT_GT(std::filesystem::file_size(encoded((folder.root() / "fine.mp4").string(), fine)), std::filesystem::file_size(folder.root() / "fast.mp4"));
}

TEST(VideoEncoderTest, WithoutFastStartTheIndexComesLast)
{
  const TemporaryFolder folder;
  VideoEncoding encoding;
  encoding.fastStart = false;
  const std::string path = encoded((folder.root() / "late.mp4").string(), encoding);
  const std::vector<std::string> types = boxes(path);
  const auto index = std::find(types.begin(), types.end(), "moov"), media = std::find(types.begin(), types.end(), "mdat");
  ASSERT_NE(index, types.end());
  ASSERT_NE(media, types.end());
  EXPECT_GT(index - types.begin(), media - types.begin());
  EXPECT_EQ(decode(path).frames.size(), 10u);
}

TEST(VideoEncoderTest, AWriterGivenUpLeavesNothingBehind)
{
  const TemporaryFolder folder;
  const std::string path = (folder.root() / "abandoned.mp4").string();
  std::string temporary;
  {
    VideoEncoder encoder(path, 30.0, 320, 240);
    temporary = encoder.temporaryPath();
    for(int i = 0; i < 5; ++i)
      encoder.push(frame(i));
    EXPECT_TRUE(std::filesystem::exists(temporary));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(temporary));
}

TEST(VideoEncoderTest, BadPathsSizesAndSettingsAreRefused)
{
  const TemporaryFolder folder;
  const std::string path = (folder.root() / "video.mp4").string();
  EXPECT_THROW(VideoEncoder((folder.root() / "odd.mp4").string(), 30.0, 321, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder((folder.root() / "video.avi").string(), 30.0, 320, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder((folder.root() / "no" / "such" / "folder.mp4").string(), 30.0, 320, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder("/proc/video.mp4", 30.0, 320, 240), std::runtime_error);
  VideoEncoding encoding;
  encoding.preset = "quick";
  EXPECT_THROW(VideoEncoder(path, 30.0, 320, 240, encoding), std::runtime_error);
  encoding = {};
  encoding.tune = "cartoon";
  EXPECT_THROW(VideoEncoder(path, 30.0, 320, 240, encoding), std::runtime_error);
  encoding = {};
  encoding.crf = 52.0;
  EXPECT_THROW(VideoEncoder(path, 30.0, 320, 240, encoding), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(folder.root())) << "a refused writer leaves no temporary";
  VideoEncoder encoder(path, 30.0, 320, 240);
  EXPECT_THROW(encoder.push(cv::Mat(240, 320, CV_8UC4)), std::logic_error) << "a frame of another kind";
}
