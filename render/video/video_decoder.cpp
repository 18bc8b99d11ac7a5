#include "render/video/video_decoder.h"

#include <cmath>
#include <limits>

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
}  // namespace

Status decode_video(const std::string& path, VideoInfo* info,
                    const std::function<void(int, const RgbaImage&)>& on_frame) {
  av_log_set_level(AV_LOG_ERROR);
  AVFormatContext* format = nullptr;
  int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (rc < 0) return Status::Error(path + ": cannot open video: " + av_error(rc));
  struct Cleanup {
    AVFormatContext** format;
    AVCodecContext* codec = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    ~Cleanup() {
      sws_freeContext(sws);
      av_packet_free(&packet);
      av_frame_free(&frame);
      avcodec_free_context(&codec);
      avformat_close_input(format);
    }
  } cleanup{&format};

  rc = avformat_find_stream_info(format, nullptr);
  if (rc < 0) return Status::Error(path + ": cannot read stream info: " + av_error(rc));
  const int stream_index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (stream_index < 0) return Status::Error(path + ": no video stream");
  AVStream* stream = format->streams[stream_index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!decoder) return Status::Error(path + ": no decoder for its codec");
  cleanup.codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(cleanup.codec, stream->codecpar);
  rc = avcodec_open2(cleanup.codec, decoder, nullptr);
  if (rc < 0) return Status::Error(path + ": cannot open decoder: " + av_error(rc));

  VideoInfo out;
  out.codec = decoder->name;
  const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  out.pixel_format = pix ? pix : "";
  out.width = stream->codecpar->width;
  out.height = stream->codecpar->height;
  if (stream->duration != AV_NOPTS_VALUE) {
    out.duration_s = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  }
  out.fps = av_q2d(stream->avg_frame_rate);

  cleanup.frame = av_frame_alloc();
  cleanup.packet = av_packet_alloc();
  RgbaImage rgba(out.width, out.height);
  auto drain = [&]() -> Status {
    for (;;) {
      const int r = avcodec_receive_frame(cleanup.codec, cleanup.frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return Status::Ok();
      if (r < 0) return Status::Error(path + ": decoding failed: " + av_error(r));
      if (on_frame) {
        cleanup.sws = sws_getCachedContext(
            cleanup.sws, cleanup.frame->width, cleanup.frame->height,
            static_cast<AVPixelFormat>(cleanup.frame->format), out.width, out.height,
            AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
        uint8_t* dst[4] = {rgba.pixels.data(), nullptr, nullptr, nullptr};
        int dst_stride[4] = {out.width * 4, 0, 0, 0};
        sws_scale(cleanup.sws, cleanup.frame->data, cleanup.frame->linesize, 0,
                  cleanup.frame->height, dst, dst_stride);
        on_frame(out.frames, rgba);
      }
      ++out.frames;
    }
  };
  while ((rc = av_read_frame(format, cleanup.packet)) >= 0) {
    if (cleanup.packet->stream_index == stream_index) {
      rc = avcodec_send_packet(cleanup.codec, cleanup.packet);
      av_packet_unref(cleanup.packet);
      if (rc < 0) return Status::Error(path + ": decoding failed: " + av_error(rc));
      if (Status s = drain(); !s.ok()) return s;
    } else {
      av_packet_unref(cleanup.packet);
    }
  }
  avcodec_send_packet(cleanup.codec, nullptr);  // flush
  if (Status s = drain(); !s.ok()) return s;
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
