/**
 * @file VideoEncoderTest.cpp
 *
 * The H.264 writer: a video decodes with OpenCV's VideoCapture with the frames, size and rate it
 * was written with and what was drawn in them, its index in front of the media data; a writer
 * given up leaves nothing behind; bad
 * paths and sizes are refused.
 */

#include "Rendering/VideoEncoder.h"
#include "Unit/TemporaryFolder.h"
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <unistd.h>

namespace
{
  /** Frame i: grey with a red square moving to the right. */
  cv::Mat frame(int i)
  {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    cv::rectangle(image, cv::Rect(10 + 4 * i, 80, 60, 60), cv::Scalar(30, 30, 220), cv::FILLED);
    return image;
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
  // The index ('moov') comes before the media data ('mdat'), right after 'ftyp'.
  {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> boxes;
    unsigned char header[8];
    for(std::uint64_t offset = 0; boxes.size() < 8 && in.seekg(static_cast<std::streamoff>(offset)) && in.read(reinterpret_cast<char*>(header), 8);)
    {
      boxes.emplace_back(reinterpret_cast<const char*>(header + 4), 4);
      const std::uint64_t size = (std::uint64_t(header[0]) << 24) | (std::uint64_t(header[1]) << 16) | (std::uint64_t(header[2]) << 8) | header[3];
      if(size < 8)
        break;
      offset += size;
    }
    ASSERT_GE(boxes.size(), 3u);
    EXPECT_EQ(boxes[0], "ftyp");
    EXPECT_EQ(boxes[1], "moov");
    EXPECT_NE(std::find(boxes.begin(), boxes.end(), "mdat"), boxes.end());
  }
  cv::VideoCapture capture(path);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 320.0);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 240.0);
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 30.0, 0.01);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 45.0);
  int decoded = 0;
  cv::Mat image;
  while(capture.read(image))
  {
    // The square's centre is red, the corner grey.
    const cv::Vec3b centre = image.at<cv::Vec3b>(110, 40 + 4 * decoded), corner = image.at<cv::Vec3b>(220, 300);
    EXPECT_GT(centre[2], 150) << "frame " << decoded;
    EXPECT_LT(centre[1], 90) << "frame " << decoded;
    EXPECT_NEAR(corner[1], 90, 12) << "frame " << decoded;
    ++decoded;
  }
  EXPECT_EQ(decoded, 45);
  std::filesystem::remove(path);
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

TEST(VideoEncoderTest, BadPathsAndSizesAreRefused)
{
  const TemporaryFolder folder;
  EXPECT_THROW(VideoEncoder((folder.root() / "odd.mp4").string(), 30.0, 321, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder((folder.root() / "video.avi").string(), 30.0, 320, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder((folder.root() / "no" / "such" / "folder.mp4").string(), 30.0, 320, 240), std::runtime_error);
  EXPECT_THROW(VideoEncoder("/proc/video.mp4", 30.0, 320, 240), std::runtime_error);
}
