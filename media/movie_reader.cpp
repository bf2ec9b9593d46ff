#include "media/movie_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "facestudy/common/input_error.h"

namespace facestudy::video {

struct MovieReader::Impl {
  std::string path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* dec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  int stream = -1;
  AVPixelFormat out = AV_PIX_FMT_RGB24;
  int out_w = 0, out_h = 0;  // 0: the frame's own size
  bool bottom_up = false;    // rows from the bottom of the picture up
  bool draining = false;     // the demuxer is at its end; the decoder gives what it holds

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&dec);
    avformat_close_input(&fmt);
  }
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(path, 0, what); }
  void Convert(std::vector<uint8_t>* rgb) {
    const int w = out_w > 0 ? out_w : frame->width, h = out_h > 0 ? out_h : frame->height;
    sws = sws_getCachedContext(sws, frame->width, frame->height,
                               static_cast<AVPixelFormat>(frame->format), w, h, out, SWS_BICUBIC,
                               nullptr, nullptr, nullptr);
    if (!sws) Fail("has frames swscale cannot convert to RGB");
    const int channels = out == AV_PIX_FMT_BGRA ? 4 : 3;
    const size_t bytes = static_cast<size_t>(w) * h * channels;
    // swscale's SIMD output writes whole vectors, up to 28 bytes past the end of a row
    // (measured; more with wider vectors): the last row would overrun the buffer. The slack
    // takes that and is dropped.
    constexpr size_t kSlack = 256;
    rgb->resize(bytes + kSlack);
    // Four planes, as swscale's interface reads (one used).
    uint8_t* dst[4] = {rgb->data(), nullptr, nullptr, nullptr};
    const int stride[4] = {w * channels, 0, 0, 0};
    if (!bottom_up) {
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
    } else {
      // Bottom-up: the source planes are read from their last row up (negative strides).
      // Not the output: a row's overrun would land on the row written before it.
      const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(static_cast<AVPixelFormat>(frame->format));
      const uint8_t* src[4] = {};
      int src_stride[4] = {};
      for (int i = 0; i < 4 && frame->data[i]; ++i) {
        const int rows =
            i == 1 || i == 2 ? AV_CEIL_RSHIFT(frame->height, d->log2_chroma_h) : frame->height;
        src[i] = frame->data[i] + static_cast<ptrdiff_t>(rows - 1) * frame->linesize[i];
        src_stride[i] = -frame->linesize[i];
      }
      sws_scale(sws, src, src_stride, 0, frame->height, dst, stride);
    }
    rgb->resize(bytes);  // keeps the capacity: the next frame reuses the buffer
  }
};

MovieReader::MovieReader(const std::filesystem::path& path, Pixels pixels, int out_width,
                         int out_height)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path.string();
  m.out_w = out_width, m.out_h = out_height;
  m.out = pixels == Pixels::kRgb24 ? AV_PIX_FMT_RGB24 : AV_PIX_FMT_BGRA;
  m.bottom_up = pixels == Pixels::kBgraBottomUp;
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an InputError instead
  if (avformat_open_input(&m.fmt, m.path.c_str(), nullptr, nullptr) < 0)
    m.Fail("cannot be opened as a movie");
  if (avformat_find_stream_info(m.fmt, nullptr) < 0) m.Fail("has no readable streams");
  m.stream = av_find_best_stream(m.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (m.stream < 0) m.Fail("has no video stream");
  const AVCodecParameters* par = m.fmt->streams[m.stream]->codecpar;
  const AVCodec* codec = avcodec_find_decoder(par->codec_id);
  if (!codec) m.Fail("has a video codec this FFmpeg cannot decode");
  m.dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(m.dec, par);
  m.dec->thread_count = 1;
  if (avcodec_open2(m.dec, codec, nullptr) < 0) m.Fail("cannot open its video decoder");
  m.packet = av_packet_alloc();
  m.frame = av_frame_alloc();
}

MovieReader::~MovieReader() = default;

int MovieReader::width() const {
  return impl_->dec->width;
}
int MovieReader::height() const {
  return impl_->dec->height;
}

double MovieReader::fps() const {
  return av_q2d(impl_->fmt->streams[impl_->stream]->avg_frame_rate);
}
std::string MovieReader::codec() const {
  return impl_->dec->codec ? impl_->dec->codec->name : "";
}
std::string MovieReader::pixel_format() const {
  const char* name = av_get_pix_fmt_name(impl_->dec->pix_fmt);
  return name ? name : "";
}

bool MovieReader::Next(std::vector<uint8_t>* rgb) {
  Impl& m = *impl_;
  while (true) {
    const int got = avcodec_receive_frame(m.dec, m.frame);
    if (got == 0) {
      if (rgb) m.Convert(rgb);
      return true;
    }
    if (got == AVERROR_EOF) return false;
    if (got != AVERROR(EAGAIN)) m.Fail("has a frame the decoder rejects");
    if (m.draining) return false;
    // Feed one more packet of the video stream (or the end-of-stream marker).
    while (true) {
      const int r = av_read_frame(m.fmt, m.packet);
      if (r < 0) {
        m.draining = true;
        avcodec_send_packet(m.dec, nullptr);
        break;
      }
      const bool ours = m.packet->stream_index == m.stream;
      if (ours && avcodec_send_packet(m.dec, m.packet) < 0) {
        av_packet_unref(m.packet);
        m.Fail("has a packet the decoder rejects");
      }
      av_packet_unref(m.packet);
      if (ours) break;
    }
  }
}

void MovieReader::Rewind() {
  Impl& m = *impl_;
  if (av_seek_frame(m.fmt, m.stream,
                    m.fmt->streams[m.stream]->start_time == AV_NOPTS_VALUE
                        ? 0
                        : m.fmt->streams[m.stream]->start_time,
                    AVSEEK_FLAG_BACKWARD) < 0)
    m.Fail("cannot seek back to its first frame");
  avcodec_flush_buffers(m.dec);
  m.draining = false;
}

}  // namespace facestudy::video
