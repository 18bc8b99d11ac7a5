#include "render/video/video_encoder.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include "sim/base/file_io.h"
#include "sim/base/thread_count.h"

namespace loopscope {

namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

// libx264 reads a frame only inside the call that encodes it (x264 copies it into its own
// picture), so the caller's planes are handed over without a copy, in refcounted buffers
// (an unrefcounted frame would be copied) whose free does nothing.
void no_free(void*, uint8_t*) {}

// Converts `frame` in `threads` bands of rows at once (disjoint rows: the same bytes on
// any count).
void convert_in_bands(const RgbaImage& frame, int threads, Yuv420Image* out) {
  size_yuv420(frame.width, frame.height, out);
  const int pairs = frame.height / 2;
  threads = std::max(1, std::min(threads, pairs / 16));
  std::vector<std::thread> helpers;
  for (int band = 1; band < threads; ++band) {
    helpers.emplace_back([&, band] {
      rgba_to_yuv420_rows(frame, 2 * (pairs * band / threads), 2 * (pairs * (band + 1) / threads),
                          out);
    });
  }
  rgba_to_yuv420_rows(frame, 0, 2 * (pairs / threads), out);
  for (std::thread& t : helpers) t.join();
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path, temporary;
  VideoOptions options;
  std::string codec_name;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  int threads = 1;          // x264's frame threads
  AVFrame* yuv = nullptr;   // an owned copy, for encoders that keep frames (not libx264)
  AVFrame* wrap = nullptr;  // the caller's planes (libx264)
  Yuv420Image converted;    // add_frame(RgbaImage)'s conversion
  AVPacket* packet = nullptr;
  int64_t next_pts = 0;
  bool header_written = false;
  bool finished = false;

  ~Impl() {
    // An unfinished file is abandoned: no trailer (it would run the faststart pass).
    if (format && !(format->oformat->flags & AVFMT_NOFILE) && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    avcodec_free_context(&codec);
    av_frame_free(&yuv);
    av_frame_free(&wrap);
    av_packet_free(&packet);
    if (!finished && !temporary.empty()) discard_temporary(temporary);
  }

  Status fail(const std::string& what, int code) {
    return Status::IoError(path + ": " + what + ": " + av_error(code));
  }

  // Sends `frame` (null: flush) and writes every packet the encoder hands back.
  Status encode(AVFrame* frame) {
    int rc = avcodec_send_frame(codec, frame);
    if (rc < 0) return fail("encoding a frame failed", rc);
    for (;;) {
      rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return Status::Ok();
      if (rc < 0) return fail("encoding a frame failed", rc);
      // One frame lasts one tick of the codec's time base; without this the last frame
      // has no duration and a 10 s clip reports 9.967 s (docs/rendering.md).
      packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) return fail("writing the video failed", rc);
    }
  }

  Status open_codec(const AVCodec* found);
  Status open_file();
  Status allocate_frames();
};

bool has_video_encoder(const std::string& name) {
  return avcodec_find_encoder_by_name(name.c_str()) != nullptr;
}

VideoEncoder::VideoEncoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoEncoder::~VideoEncoder() = default;
const std::string& VideoEncoder::codec_name() const { return impl_->codec_name; }
int VideoEncoder::frames_written() const { return static_cast<int>(impl_->next_pts); }

namespace {

// Size, rate and quality within what the encoder takes (docs/rendering.md "Limits").
Status check_video_options(const std::string& path, const VideoOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width % 2 || o.height % 2) {
    return Status::InvalidArgument(path +
                                   ": video size must be positive and even (yuv420p halves the "
                                   "chroma planes); got " +
                                   std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (o.width > kMaxVideoSide || o.height > kMaxVideoSide) {
    return Status::InvalidArgument(
        path + ": video size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
        " is larger than " + std::to_string(kMaxVideoSide) + "x" + std::to_string(kMaxVideoSide));
  }
  if (o.fps < 1 || o.fps > kMaxVideoFps) {
    return Status::InvalidArgument(path + ": fps must be in 1.." + std::to_string(kMaxVideoFps));
  }
  if (o.crf < 0 || o.crf > 51) return Status::InvalidArgument(path + ": crf must be in 0..51");
  return Status::Ok();
}

// The muxer the output's extension names: MP4 (.mp4, .m4v), QuickTime (.mov) or Matroska
// (.mkv). Anything else is refused rather than written as MP4 under another name.
Status find_container(const std::string& path, const char** muxer) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string lower;
  for (char c : ext) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".mp4" || lower == ".m4v") {
    *muxer = "mp4";
  } else if (lower == ".mov") {
    *muxer = "mov";
  } else if (lower == ".mkv") {
    *muxer = "matroska";
  } else {
    return Status::InvalidArgument(path + ": cannot write a video as '" +
                                   (ext.empty() ? std::string("(no extension)") : ext) +
                                   "': name it .mp4 (or .m4v), .mov or .mkv");
  }
  return Status::Ok();
}

// The encoder o.codec names: auto is libx264, else MPEG-4 Part 2.
Status find_video_codec(const std::string& path, const VideoOptions& o, const AVCodec** out) {
  const AVCodec* codec = nullptr;
  if (o.codec == "auto") {
    codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  } else if (o.codec == "libx264" || o.codec == "mpeg4") {
    codec = avcodec_find_encoder_by_name(o.codec.c_str());
  } else {
    return Status::InvalidArgument(path + ": unknown codec '" + o.codec +
                                   "' (auto, libx264 or mpeg4)");
  }
  if (!codec) {
    return Status::NotFound(path + ": this FFmpeg has no '" + o.codec + "' encoder" +
                            (o.codec == "libx264" ? " (install libx264 / use --codec mpeg4)" : ""));
  }
  *out = codec;
  return Status::Ok();
}

}  // namespace

// The codec context: size, rate, threads, colour tags, and the codec's own options.
Status VideoEncoder::Impl::open_codec(const AVCodec* found) {
  const VideoOptions& o = options;
  codec = avcodec_alloc_context3(found);
  AVCodecContext* c = codec;
  c->width = o.width;
  c->height = o.height;
  c->time_base = AVRational{1, o.fps};
  c->framerate = AVRational{o.fps, 1};
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->gop_size = 2 * o.fps;
  // A fixed count unless asked: x264's bytes depend on it, so not on the core count.
  threads = o.threads > 0 ? o.threads : kDefaultVideoThreads;
  c->thread_count = threads;
  // BT.601 limited range, as render/video/yuv420.h converts: tagged, or players guess (BT.709
  // for HD, shifting the colours).
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codec_options = nullptr;
  if (codec_name == "libx264") {
    av_dict_set(&codec_options, "preset", o.preset.c_str(), 0);
    av_dict_set_int(&codec_options, "crf", o.crf, 0);
    // Frame threads (libavcodec's default for libx264) are deterministic for a thread
    // count; cpu-independent makes the bytes the same on every CPU too (x264's SIMD is
    // otherwise allowed approximations, e.g. in mbtree, that differ between processors).
    av_dict_set(&codec_options, "x264-params", "cpu-independent=1", 0);
  } else {
    // MPEG-4 Part 2 has no CRF: a fixed quantiser that roughly tracks it.
    c->flags |= AV_CODEC_FLAG_QSCALE;
    c->global_quality = FF_QP2LAMBDA * std::max(2, std::min(31, o.crf / 3));
  }
  const int rc = avcodec_open2(c, found, &codec_options);
  av_dict_free(&codec_options);
  if (rc < 0) return fail("cannot open the " + codec_name + " encoder", rc);
  return Status::Ok();
}

// The video stream, the temporary file and the MP4 header (index at the front).
Status VideoEncoder::Impl::open_file() {
  stream = avformat_new_stream(format, nullptr);
  if (!stream) return Status::IoError(path + ": cannot add a video stream");
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = codec->framerate;
  int rc = avcodec_parameters_from_context(stream->codecpar, codec);
  if (rc < 0) return fail("cannot set the stream parameters", rc);

  rc = avio_open(&format->pb, temporary.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return fail("cannot write the video", rc);
  AVDictionary* mux_options = nullptr;
  // MP4 and QuickTime: the index at the front, so a browser plays the file while it loads.
  if (std::string(format->oformat->name) != "matroska") {
    av_dict_set(&mux_options, "movflags", "+faststart", 0);
  }
  rc = avformat_write_header(format, &mux_options);
  av_dict_free(&mux_options);
  if (rc < 0) return fail("cannot write the video header", rc);
  header_written = true;
  return Status::Ok();
}

// libx264 takes the caller's planes (wrap); other encoders get a copy (yuv).
Status VideoEncoder::Impl::allocate_frames() {
  if (codec_name == "libx264") {
    wrap = av_frame_alloc();
    if (!wrap) return Status::IoError(path + ": out of memory");
  } else {
    yuv = av_frame_alloc();
    if (!yuv) return Status::IoError(path + ": out of memory");
    yuv->format = AV_PIX_FMT_YUV420P;
    yuv->width = options.width;
    yuv->height = options.height;
    const int rc = av_frame_get_buffer(yuv, 0);
    if (rc < 0) return fail("cannot allocate a frame", rc);
  }
  packet = av_packet_alloc();
  return Status::Ok();
}

Status check_video_container(const std::string& path) {
  const char* muxer = nullptr;
  return find_container(path, &muxer);
}

Status VideoEncoder::open(const std::string& path, const VideoOptions& o,
                          std::unique_ptr<VideoEncoder>* out) {
  if (Status s = check_video_options(path, o); !s.ok()) return s;
  const char* muxer = nullptr;
  if (Status s = find_container(path, &muxer); !s.ok()) return s;
  av_log_set_level(AV_LOG_ERROR);  // x264's banner and statistics are not for our users
  const AVCodec* codec = nullptr;
  if (Status s = find_video_codec(path, o, &codec); !s.ok()) return s;

  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = o;
  impl->codec_name = codec->name;
  impl->temporary = temporary_path_for(path);
  const int rc =
      avformat_alloc_output_context2(&impl->format, nullptr, muxer, impl->temporary.c_str());
  if (rc < 0 || !impl->format)
    return impl->fail(std::string("cannot set up the ") + muxer + " muxer", rc);
  if (Status s = impl->open_codec(codec); !s.ok()) return s;
  if (Status s = impl->open_file(); !s.ok()) return s;
  if (Status s = impl->allocate_frames(); !s.ok()) return s;
  out->reset(new VideoEncoder(std::move(impl)));
  return Status::Ok();
}

Status VideoEncoder::add_frame(const RgbaImage& frame) {
  Impl& m = *impl_;
  if (frame.width != m.options.width || frame.height != m.options.height) {
    return Status::InvalidArgument(
        m.path + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
        ", the video " + std::to_string(m.options.width) + "x" + std::to_string(m.options.height));
  }
  convert_in_bands(frame, std::min(m.threads, core_count()), &m.converted);
  return add_frame(m.converted);
}

Status VideoEncoder::add_frame(const Yuv420Image& frame) {
  Impl& m = *impl_;
  if (m.finished) return Status::InvalidArgument(m.path + ": frame added after finish()");
  if (frame.width != m.options.width || frame.height != m.options.height) {
    return Status::InvalidArgument(
        m.path + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
        ", the video " + std::to_string(m.options.width) + "x" + std::to_string(m.options.height));
  }
  const size_t luma = static_cast<size_t>(frame.width) * frame.height;
  if (frame.y.size() != luma || frame.u.size() != luma / 4 || frame.v.size() != luma / 4) {
    return Status::InvalidArgument(m.path + ": a yuv420p frame's planes do not match its size");
  }
  uint8_t* planes[4] = {const_cast<uint8_t*>(frame.y.data()), const_cast<uint8_t*>(frame.u.data()),
                        const_cast<uint8_t*>(frame.v.data()), nullptr};
  const size_t sizes[3] = {frame.y.size(), frame.u.size(), frame.v.size()};
  const int strides[4] = {frame.width, frame.width / 2, frame.width / 2, 0};
  AVFrame* f = m.wrap;
  if (f) {  // libx264
    f->format = AV_PIX_FMT_YUV420P;
    f->width = frame.width;
    f->height = frame.height;
    for (int p = 0; p < 3; ++p) {
      f->buf[p] = av_buffer_create(planes[p], sizes[p], no_free, nullptr, AV_BUFFER_FLAG_READONLY);
      if (!f->buf[p]) {
        av_frame_unref(f);
        return Status::IoError(m.path + ": out of memory");
      }
      f->data[p] = planes[p];
      f->linesize[p] = strides[p];
    }
  } else {
    // Other encoders may keep the frame past this call (libavcodec's frame threads): copy.
    f = m.yuv;
    const int rc = av_frame_make_writable(f);  // the encoder may still hold the last one
    if (rc < 0) return m.fail("cannot allocate a frame", rc);
    av_image_copy(f->data, f->linesize, const_cast<const uint8_t**>(planes), strides,
                  AV_PIX_FMT_YUV420P, frame.width, frame.height);
  }
  f->pts = m.next_pts++;
  const Status s = m.encode(f);
  // Drained to EAGAIN: the encoder has let go of the caller's planes.
  if (f == m.wrap) av_frame_unref(m.wrap);
  return s;
}

Status VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return Status::Ok();
  if (m.next_pts == 0)
    return Status::InvalidArgument(m.path + ": no frames to encode (empty time window?)");
  if (Status s = m.encode(nullptr); !s.ok()) return s;
  int rc = av_write_trailer(m.format);
  if (rc < 0) return m.fail("cannot finish the video (its index)", rc);
  rc = avio_closep(&m.format->pb);
  if (rc < 0) return m.fail("cannot close the video", rc);
  m.finished = true;
  return commit_temporary(m.temporary, m.path);
}

}  // namespace loopscope
