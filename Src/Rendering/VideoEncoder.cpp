/**
 * @file Rendering/VideoEncoder.cpp
 */

#include "VideoEncoder.h"
#include "Platform/OutputFile.h"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>
extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace
{
  /** Where the encoder writes: beside a file it replaces, in the temporary folder for a device or a FIFO. */
  std::string temporaryFor(const std::string& path, const OutputTarget::Target& target)
  {
    const std::string suffix = ".partial-" + std::to_string(getpid()) + ".mp4";
    if(target.kind == OutputTarget::direct)
      return (std::filesystem::temp_directory_path() / ("mcsdaVideo" + suffix)).string();
    const std::filesystem::path final(target.path);
    const std::filesystem::path folder = final.has_parent_path() ? final.parent_path() : std::filesystem::path(".");
    if(!std::filesystem::is_directory(folder))
      throw std::runtime_error(path + ": the folder " + folder.string() + " does not exist");
    return (folder / ("." + final.stem().string() + suffix)).string();
  }

  std::string errorText(int code)
  {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof(text));
    return text;
  }

  template<typename Names>
  bool isOneOf(const std::string& name, const Names& names)
  {
    for(const char* known : names)
      if(name == known)
        return true;
    return false;
  }
}

struct VideoEncoder::Codec
{
  AVFormatContext* format = nullptr;
  AVCodecContext* context = nullptr;
  AVStream* stream = nullptr;
  SwsContext* converter = nullptr;
  AVPacket* packet = nullptr;
  std::vector<AVFrame*> pictures;

  ~Codec()
  {
    for(AVFrame*& picture : pictures)
      av_frame_free(&picture);
    av_packet_free(&packet);
    sws_freeContext(converter);
    avcodec_free_context(&context);
    if(format && !(format->oformat->flags & AVFMT_NOFILE))
      avio_closep(&format->pb);
    avformat_free_context(format);
  }

  /** Moves the encoder's finished packets into the file (all of them once flushed); throws std::runtime_error. */
  void drain(const std::string& path)
  {
    for(;;)
    {
      const int received = avcodec_receive_packet(context, packet);
      if(received == AVERROR(EAGAIN) || received == AVERROR_EOF)
        return;
      if(received < 0)
        throw std::runtime_error(path + ": H.264 encoding failed: " + errorText(received));
      av_packet_rescale_ts(packet, context->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int written = av_interleaved_write_frame(format, packet);
      if(written < 0)
        throw std::runtime_error(path + ": cannot write the video: " + errorText(written));
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, double fps, int width, int height, const VideoEncoding& encoding) : path(path), codec(std::make_unique<Codec>())
{
  if(width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::runtime_error("the video size must be even for H.264 (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  if(!isOneOf(encoding.preset, VideoEncoding::presets))
    throw std::runtime_error("x264 has no preset '" + encoding.preset + "'");
  if(!encoding.tune.empty() && !isOneOf(encoding.tune, VideoEncoding::tunes))
    throw std::runtime_error("x264 has no tune '" + encoding.tune + "'");
  if(!(encoding.crf >= 0.0 && encoding.crf <= 51.0))
    throw std::runtime_error("the constant rate factor must be in [0, 51]");
  const OutputTarget::Target target = OutputTarget::resolve(path);
  if(target.kind == OutputTarget::replaced && std::filesystem::path(path).extension() != ".mp4")
    throw std::runtime_error(path + ": the video must be an .mp4 file");
  temporary = temporaryFor(path, target);

  av_log_set_level(AV_LOG_ERROR); // x264's and the muxer's statistics are not for the console
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if(!h264)
    throw std::runtime_error(path + ": this FFmpeg has no libx264 encoder");
  if(avformat_alloc_output_context2(&codec->format, nullptr, "mp4", temporary.c_str()) < 0)
    throw std::runtime_error(path + ": FFmpeg cannot write MP4");
  codec->stream = avformat_new_stream(codec->format, nullptr);
  codec->context = avcodec_alloc_context3(h264);
  codec->packet = av_packet_alloc();
  if(!codec->stream || !codec->context || !codec->packet)
    throw std::runtime_error(path + ": out of memory for the encoder");

  AVCodecContext& context = *codec->context;
  const AVRational rate = av_d2q(fps, 100000);
  context.width = width;
  context.height = height;
  context.pix_fmt = AV_PIX_FMT_YUV420P;
  context.framerate = rate;
  context.time_base = av_inv_q(rate);
  // swscale converts with BT.601's coefficients (its default) into the limited range; the stream says so.
  context.colorspace = AVCOL_SPC_SMPTE170M;
  context.color_primaries = AVCOL_PRI_SMPTE170M;
  context.color_trc = AVCOL_TRC_SMPTE170M;
  context.color_range = AVCOL_RANGE_MPEG;
  if(codec->format->oformat->flags & AVFMT_GLOBALHEADER)
    context.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(context.priv_data, "preset", encoding.preset.c_str(), 0);
  if(!encoding.tune.empty())
    av_opt_set(context.priv_data, "tune", encoding.tune.c_str(), 0);
  av_opt_set_double(context.priv_data, "crf", encoding.crf, 0);
  const int opened = avcodec_open2(&context, h264, nullptr);
  if(opened < 0)
    throw std::runtime_error(path + ": libx264 refuses the settings (preset " + encoding.preset + ", tune " + (encoding.tune.empty() ? "none" : encoding.tune) + "): " + errorText(opened));
  if(avcodec_parameters_from_context(codec->stream->codecpar, &context) < 0)
    throw std::runtime_error(path + ": cannot describe the video stream");
  codec->stream->time_base = context.time_base;
  codec->stream->avg_frame_rate = rate;

  registration = OutputTemporaries::add(temporary);
  const int created = avio_open(&codec->format->pb, temporary.c_str(), AVIO_FLAG_WRITE);
  if(created < 0)
  {
    removeTemporaries();
    throw std::runtime_error(path + ": cannot write a video there: " + errorText(created));
  }
  AVDictionary* muxing = nullptr;
  if(encoding.fastStart)
    av_dict_set(&muxing, "movflags", "+faststart", 0);
  const int header = avformat_write_header(codec->format, &muxing);
  av_dict_free(&muxing);
  if(header < 0)
  {
    removeTemporaries();
    throw std::runtime_error(path + ": cannot write the MP4's header: " + errorText(header));
  }

  codec->converter = sws_getContext(width, height, AV_PIX_FMT_BGR24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  for(std::size_t i = 0; i < capacity; ++i)
  {
    AVFrame* picture = av_frame_alloc();
    codec->pictures.push_back(picture);
    if(!picture)
      break;
    picture->format = AV_PIX_FMT_YUV420P;
    picture->width = width;
    picture->height = height;
    if(av_frame_get_buffer(picture, 0) < 0)
      break;
    unused.push_back(picture);
  }
  if(!codec->converter || unused.size() != capacity)
  {
    removeTemporaries();
    throw std::runtime_error(path + ": out of memory for the encoder");
  }
  thread = std::thread([this] { encode(); });
}

VideoEncoder::~VideoEncoder()
{
  if(!finished)
    abandon();
}

void VideoEncoder::push(const cv::Mat& frame)
{
  if(frame.type() != CV_8UC3 || frame.cols != codec->context->width || frame.rows != codec->context->height)
    throw std::logic_error("VideoEncoder::push: the frame is not BGR of the video's size");
  AVFrame* picture = nullptr;
  {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [this] { return !unused.empty() || !failure.empty(); });
    if(!failure.empty())
      throw std::runtime_error(failure);
    picture = unused.back();
    unused.pop_back();
  }
  // The encoder has let go of the picture's buffer (libx264 copies a picture when it takes it); if not, this gives it a new one.
  if(av_frame_make_writable(picture) < 0)
    throw std::runtime_error(path + ": out of memory for the encoder");
  const std::uint8_t* source[1] = {frame.data};
  const int sourceStride[1] = {static_cast<int>(frame.step[0])};
  sws_scale(codec->converter, source, sourceStride, 0, frame.rows, picture->data, picture->linesize);
  picture->pts = pushed++;
  std::lock_guard<std::mutex> lock(mutex);
  queued.push_back(picture);
  changed.notify_all();
}

void VideoEncoder::encode()
{
  try
  {
    for(;;)
    {
      AVFrame* picture = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [this] { return !queued.empty() || closing; });
        if(queued.empty())
          break;
        picture = queued.front();
        queued.pop_front();
      }
      const int sent = avcodec_send_frame(codec->context, picture);
      {
        std::lock_guard<std::mutex> lock(mutex);
        unused.push_back(picture);
        changed.notify_all();
      }
      if(sent < 0)
        throw std::runtime_error(path + ": H.264 encoding failed: " + errorText(sent));
      codec->drain(path);
    }
  }
  catch(const std::exception& error)
  {
    std::lock_guard<std::mutex> lock(mutex);
    failure = error.what();
    changed.notify_all();
  }
}

void VideoEncoder::stop()
{
  {
    std::lock_guard<std::mutex> lock(mutex);
    closing = true;
    changed.notify_all();
  }
  if(thread.joinable())
    thread.join();
}

void VideoEncoder::finish()
{
  stop();
  try
  {
    if(!failure.empty())
      throw std::runtime_error(failure);
    const int flushed = avcodec_send_frame(codec->context, nullptr);
    if(flushed < 0)
      throw std::runtime_error(path + ": H.264 encoding failed: " + errorText(flushed));
    codec->drain(path);
    // With fastStart the muxer moves the index in front of the media data here.
    const int trailer = av_write_trailer(codec->format);
    if(trailer < 0)
      throw std::runtime_error(path + ": cannot complete the video: " + errorText(trailer));
    const int closed = avio_closep(&codec->format->pb);
    if(closed < 0)
      throw std::runtime_error(path + ": cannot complete the video: " + errorText(closed));
    moveToTarget();
  }
  catch(const std::exception&)
  {
    removeTemporaries();
    finished = true;
    throw;
  }
  removeTemporaries();
  finished = true;
}

void VideoEncoder::moveToTarget()
{
  if(OutputTarget::resolve(path).kind == OutputTarget::direct)
  {
    std::ifstream in(temporary, std::ios::binary);
    OutputFile out(path);
    std::vector<char> buffer(1 << 20);
    while(in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
      out.write(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if(in.bad())
      throw std::runtime_error(temporary + ": cannot read the encoded video");
    out.commit();
    return;
  }
  std::error_code error;
  std::filesystem::rename(temporary, OutputTarget::resolve(path).path, error);
  if(error)
    throw std::runtime_error(path + ": cannot move the finished video there: " + error.message());
}

void VideoEncoder::removeTemporaries()
{
  if(codec && codec->format && codec->format->pb)
    avio_closep(&codec->format->pb);
  std::remove(temporary.c_str());
  OutputTemporaries::forget(registration);
  registration = -1;
}

void VideoEncoder::abandon()
{
  {
    std::lock_guard<std::mutex> lock(mutex);
    queued.clear(); // the pictures stay in codec->pictures, which frees them
  }
  stop();
  removeTemporaries();
  finished = true;
}
