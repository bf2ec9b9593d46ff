#include "media/remux.h"

extern "C" {
#include <libavformat/avformat.h>
}

#include <string>
#include <system_error>
#include <vector>

#include "facestudy/common/input_error.h"

namespace facestudy::video {

namespace fs = std::filesystem;

namespace {

// The contexts, closed and freed however the copy ends; the temporary removed unless kept.
struct Remux {
  AVFormatContext* in = nullptr;
  AVFormatContext* out = nullptr;
  AVPacket* packet = nullptr;
  fs::path tmp;
  bool keep = false;
  ~Remux() {
    av_packet_free(&packet);
    avformat_close_input(&in);
    if (out) {
      if (out->pb) avio_closep(&out->pb);
      avformat_free_context(out);
    }
    std::error_code ec;
    if (!keep && !tmp.empty()) fs::remove(tmp, ec);
  }
};

}  // namespace

void RemuxFaststart(const fs::path& source, const fs::path& destination) {
  Remux r;
  auto bad = [&](const std::string& what) { throw InputError(source.string(), 0, what); };
  if (avformat_open_input(&r.in, source.c_str(), nullptr, nullptr) < 0)
    bad("cannot be opened as a movie");
  if (avformat_find_stream_info(r.in, nullptr) < 0) bad("has no readable streams");
  r.tmp = destination.string() + ".tmp-remux";
  if (avformat_alloc_output_context2(&r.out, nullptr, "mp4", r.tmp.c_str()) < 0)
    bad("cannot be rewritten as MP4");
  std::vector<int> map(r.in->nb_streams, -1);
  for (unsigned s = 0; s < r.in->nb_streams; ++s) {
    const AVCodecParameters* par = r.in->streams[s]->codecpar;
    if (par->codec_type != AVMEDIA_TYPE_VIDEO && par->codec_type != AVMEDIA_TYPE_AUDIO) continue;
    AVStream* o = avformat_new_stream(r.out, nullptr);
    if (!o || avcodec_parameters_copy(o->codecpar, par) < 0) bad("cannot copy its streams");
    o->codecpar->codec_tag = 0;
    o->time_base = r.in->streams[s]->time_base;
    map[s] = o->index;
  }
  if (avio_open(&r.out->pb, r.tmp.c_str(), AVIO_FLAG_WRITE) < 0)
    throw InputError(destination.string(), 0, "cannot be written (folder missing or read-only)");
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "movflags", "+faststart", 0);
  const int header = avformat_write_header(r.out, &opts);
  av_dict_free(&opts);
  if (header < 0) bad("cannot be rewritten as MP4 (its streams' codecs)");
  r.packet = av_packet_alloc();
  while (av_read_frame(r.in, r.packet) >= 0) {
    const int s = r.packet->stream_index;
    if (s < 0 || s >= static_cast<int>(map.size()) || map[static_cast<size_t>(s)] < 0) {
      av_packet_unref(r.packet);
      continue;
    }
    AVStream* o = r.out->streams[map[static_cast<size_t>(s)]];
    av_packet_rescale_ts(r.packet, r.in->streams[s]->time_base, o->time_base);
    r.packet->stream_index = o->index;
    r.packet->pos = -1;
    if (av_interleaved_write_frame(r.out, r.packet) < 0) bad("cannot be copied packet by packet");
  }
  if (av_write_trailer(r.out) < 0) bad("cannot be rewritten with its index first");
  avio_closep(&r.out->pb);
  std::error_code ec;
  fs::rename(r.tmp, destination, ec);
  if (ec) throw InputError(destination.string(), 0, "cannot be written: " + ec.message());
  r.keep = true;
}

}  // namespace facestudy::video
