#include "render/video/video_decoder.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace loopscope {

namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

// One open video: its container, its first video stream's decoder, and what converts
// decoded frames to RGBA; freed together.
struct Decoder {
  std::string path;
  AVFormatContext* format = nullptr;
  int stream_index = -1;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;

  ~Decoder() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }

  Status error(const std::string& what, int code) const {
    return Status::Corrupt(path + ": " + what + ": " + av_error(code));
  }

  // Opens the file and the decoder of its best video stream; fills in what the stream
  // says of itself (codec, pixel format, size, duration, rate).
  Status open(VideoInfo* info) {
    int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (rc < 0) return error("cannot open video", rc);
    rc = avformat_find_stream_info(format, nullptr);
    if (rc < 0) return error("cannot read stream info", rc);
    stream_index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream_index < 0) return Status::Corrupt(path + ": no video stream");
    const AVStream* stream = format->streams[stream_index];
    const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
    if (!decoder) return Status::Corrupt(path + ": no decoder for its codec");
    codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec, stream->codecpar);
    rc = avcodec_open2(codec, decoder, nullptr);
    if (rc < 0) return error("cannot open decoder", rc);

    info->codec = decoder->name;
    const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
    info->pixel_format = pix ? pix : "";
    info->width = stream->codecpar->width;
    info->height = stream->codecpar->height;
    if (stream->duration != AV_NOPTS_VALUE) {
      info->duration_s = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
    }
    info->fps = av_q2d(stream->avg_frame_rate);
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    return Status::Ok();
  }

  // The decoded frame as RGBA into *rgba (its size is the stream's).
  void to_rgba(RgbaImage* rgba) {
    sws = sws_getCachedContext(sws, frame->width, frame->height,
                               static_cast<AVPixelFormat>(frame->format), rgba->width, rgba->height,
                               AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    uint8_t* dst[4] = {rgba->pixels.data(), nullptr, nullptr, nullptr};
    int dst_stride[4] = {rgba->width * 4, 0, 0, 0};
    sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
  }

  // Every frame the decoder has ready: counted, and handed to on_frame if there is one.
  Status drain(const std::function<void(int, const RgbaImage&)>& on_frame, RgbaImage* rgba,
               VideoInfo* info) {
    for (;;) {
      const int r = avcodec_receive_frame(codec, frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return Status::Ok();
      if (r < 0) return error("decoding failed", r);
      if (on_frame) {
        to_rgba(rgba);
        on_frame(info->frames, *rgba);
      }
      ++info->frames;
    }
  }
};

}  // namespace

Status decode_video(const std::string& path, VideoInfo* info,
                    const std::function<void(int, const RgbaImage&)>& on_frame) {
  av_log_set_level(AV_LOG_ERROR);
  Decoder d;
  d.path = path;
  VideoInfo out;
  if (Status s = d.open(&out); !s.ok()) return s;
  RgbaImage rgba(out.width, out.height);
  int rc = 0;
  while ((rc = av_read_frame(d.format, d.packet)) >= 0) {
    if (d.packet->stream_index == d.stream_index) {
      rc = avcodec_send_packet(d.codec, d.packet);
      av_packet_unref(d.packet);
      if (rc < 0) return d.error("decoding failed", rc);
      if (Status s = d.drain(on_frame, &rgba, &out); !s.ok()) return s;
    } else {
      av_packet_unref(d.packet);
    }
  }
  avcodec_send_packet(d.codec, nullptr);  // flush
  if (Status s = d.drain(on_frame, &rgba, &out); !s.ok()) return s;
  *info = out;
  return Status::Ok();
}

double psnr_rgb(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height) return 0.0;
  double sum = 0.0;
  const size_t n = a.pixels.size();
  for (size_t i = 0; i < n; i += 4) {
    for (size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.pixels[i + c]) - static_cast<double>(b.pixels[i + c]);
      sum += d * d;
    }
  }
  const double mse = sum / (static_cast<double>(n / 4) * 3.0);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace loopscope
