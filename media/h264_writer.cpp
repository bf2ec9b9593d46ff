#include "media/h264_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>
#include <fstream>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "media/movie_reader.h"

namespace facestudy::video {

namespace {
std::string AvError(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof buf);
  return buf;
}
void Check(int err, const char* what) {
  if (err < 0) throw std::runtime_error(std::string(what) + ": " + AvError(err));
}
}  // namespace

struct H264Mp4Writer::Impl {
  std::filesystem::path path, tmp;
  H264Options options;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVFrame* rgb_frame = nullptr;  // the caller's RGB, copied to rows that swscale may overread
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int64_t next_pts = 0;
  bool finished = false;

  void Drain(bool flush) {
    if (flush) Check(avcodec_send_frame(enc, nullptr), "flushing the encoder");
    while (true) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) break;
      Check(r, "encoding");
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Check(av_interleaved_write_frame(fmt, packet), "writing a packet");
    }
  }
  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_frame_free(&rgb_frame);
    av_packet_free(&packet);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
    if (!finished) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
    }
  }
};

H264Mp4Writer::H264Mp4Writer(const std::filesystem::path& path, const H264Options& o)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.tmp = path;
  m.tmp += ".tmp-" + std::to_string(::getpid()) + ".mp4";
  m.options = o;
  av_log_set_level(AV_LOG_ERROR);  // errors still reach the exceptions below
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec)
    throw std::runtime_error(
        "libavcodec has no libx264 encoder (apt-get install libavcodec59 with x264)");
  Check(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp.c_str()),
        "creating the MP4 muxer");
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.enc->width = o.width, m.enc->height = o.height;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->time_base = AVRational{1, o.fps};
  m.enc->framerate = AVRational{o.fps, 1};
  m.enc->gop_size = o.fps;
  m.enc->thread_count = o.threads;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(m.enc->priv_data, "preset", o.preset.c_str(), 0);
  av_opt_set(m.enc->priv_data, "crf", std::to_string(o.crf).c_str(), 0);
  Check(avcodec_open2(m.enc, codec, nullptr), "opening libx264");
  Check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "copying encoder parameters");
  m.stream->time_base = m.enc->time_base;
  m.stream->avg_frame_rate = m.enc->framerate;
  if (avio_open(&m.fmt->pb, m.tmp.c_str(), AVIO_FLAG_WRITE) < 0)
    throw InputError(path.string(), 0, "cannot be written (folder missing or read-only)");
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "movflags", "+faststart", 0);
  const int r = avformat_write_header(m.fmt, &opts);
  av_dict_free(&opts);
  Check(r, "writing the MP4 header");
  m.frame = av_frame_alloc();
  m.frame->format = AV_PIX_FMT_YUV420P, m.frame->width = o.width, m.frame->height = o.height;
  Check(av_frame_get_buffer(m.frame, 0), "allocating a frame");
  m.rgb_frame = av_frame_alloc();
  m.rgb_frame->format = AV_PIX_FMT_RGB24, m.rgb_frame->width = o.width,
  m.rgb_frame->height = o.height;
  Check(av_frame_get_buffer(m.rgb_frame, 0), "allocating a frame");
  m.packet = av_packet_alloc();
  m.sws = sws_getContext(o.width, o.height, AV_PIX_FMT_RGB24, o.width, o.height, AV_PIX_FMT_YUV420P,
                         SWS_BICUBIC, nullptr, nullptr, nullptr);
  // Full-range-free BT.601, the default every player assumes for SD sizes.
}

H264Mp4Writer::~H264Mp4Writer() = default;

int H264Mp4Writer::frames() const {
  return static_cast<int>(impl_->next_pts);
}

void H264Mp4Writer::Add(const std::vector<uint8_t>& rgb) {
  Impl& m = *impl_;
  Check(av_frame_make_writable(m.frame), "making a frame writable");
  const int row = m.options.width * 3;
  if (rgb.size() != static_cast<size_t>(row) * m.options.height)
    throw std::logic_error("H264Mp4Writer::Add: a frame of " + std::to_string(rgb.size()) +
                           " bytes, not width x height x 3");
  // swscale reads and writes whole SIMD vectors, past the end of a row and of the last
  // one: it gets frames that libavutil allocated (aligned rows, padded ends) and arrays
  // of four planes, as its interface requires, never the caller's unpadded vector.
  Check(av_frame_make_writable(m.rgb_frame), "making a frame writable");
  av_image_copy_plane(m.rgb_frame->data[0], m.rgb_frame->linesize[0], rgb.data(), row, row,
                      m.options.height);
  sws_scale(m.sws, m.rgb_frame->data, m.rgb_frame->linesize, 0, m.options.height, m.frame->data,
            m.frame->linesize);
  m.frame->pts = m.next_pts++;
  Check(avcodec_send_frame(m.enc, m.frame), "encoding");
  m.Drain(false);
}

void H264Mp4Writer::Finish() {
  Impl& m = *impl_;
  m.Drain(true);
  Check(av_write_trailer(m.fmt), "writing the MP4 index");
  avio_closep(&m.fmt->pb);
  std::error_code ec;
  std::filesystem::rename(m.tmp, m.path, ec);
  if (ec) throw InputError(m.path.string(), 0, "cannot rename into place: " + ec.message());
  m.finished = true;
}

}  // namespace facestudy::video
