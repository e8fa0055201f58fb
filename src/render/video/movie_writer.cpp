#include "render/video/movie_writer.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "render/video/libav.h"

namespace flyer {
namespace {

std::string av_message(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// Internal failures (out of memory, the encoder) are exit 1; only what the user gave (the
// path, the dimensions) is InputError, exit 2.
[[noreturn]] void internal(const std::string& where, const std::string& what, int code = 0) {
  throw std::runtime_error(where + what + (code < 0 ? ": " + av_message(code) : ""));
}

void check(int code, const std::string& where, const std::string& what) {
  if (code < 0) internal(where, what, code);
}

}  // namespace

MovieFormat movie_format(const std::filesystem::path& path, const std::string& option) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".mp4") return MovieFormat::kMp4;
  if (ext == ".webm") return MovieFormat::kWebm;
  if (ext == ".gif") return MovieFormat::kGif;
  throw InputError(option + ": " + path.string() + ": expected a .mp4, .webm or .gif file");
}

void check_x264_preset(const std::string& preset, const std::string& option) {
  // x264's x264_preset_names, fastest first.
  static const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster",
                                         "fast",      "medium",    "slow",     "slower",
                                         "veryslow",  "placebo"};
  std::string list;
  for (const char* p : kPresets) {
    if (preset == p) return;
    list += (list.empty() ? "" : ", ") + std::string(p);
  }
  throw InputError(option + ": \"" + preset + "\" is not a libx264 preset (" + list + ")");
}

struct MovieWriter::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;

  ~Av() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

MovieWriter::MovieWriter(const std::filesystem::path& path, int width, int height,
                         const MovieOptions& o, const Provenance& tags)
    : file_(path), width_(width), height_(height), av_(std::make_unique<Av>()) {
  const std::string where = path.string() + ": ";
  const MovieFormat format = movie_format(path);
  if (format == MovieFormat::kGif) internal(where, "GIFs are written by GifWriter");
  const bool webm = format == MovieFormat::kWebm;
  const std::string encoder = webm ? "libvpx-vp9" : "libx264";
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw InputError(where + (webm ? "VP9" : "H.264") + " needs even, positive dimensions");
  }
  Av& a = *av_;
  load_libav();
  av_log_set_level(AV_LOG_ERROR);
  const std::string temp = file_.temp_path().string();
  check(avformat_alloc_output_context2(&a.format, nullptr, webm ? "webm" : "mp4", temp.c_str()),
        where, "cannot create the container");
  for (const auto& [key, value] : tags) {
    check(av_dict_set(&a.format->metadata, key.c_str(), value.c_str(), 0), where,
          "out of memory for the metadata");
  }
  const AVCodec* codec = avcodec_find_encoder_by_name(encoder.c_str());
  if (codec == nullptr) internal(where, "libavcodec has no " + encoder + " encoder");
  a.stream = avformat_new_stream(a.format, nullptr);
  if (a.stream == nullptr) internal(where, "out of memory for a stream");
  a.codec = avcodec_alloc_context3(codec);
  if (a.codec == nullptr) internal(where, "out of memory for the encoder");
  a.codec->width = width;
  a.codec->height = height;
  a.codec->time_base = AVRational{1, o.fps};
  a.codec->framerate = AVRational{o.fps, 1};
  a.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  a.codec->gop_size = 2 * o.fps;
  a.codec->thread_count = o.threads;
  a.codec->color_range = AVCOL_RANGE_MPEG;
  a.codec->colorspace = AVCOL_SPC_SMPTE170M;              // rgba_to_yuv420p's matrix (BT.601)
  a.codec->chroma_sample_location = AVCHROMA_LOC_CENTER;  // and its 2x2 means
  a.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  a.codec->color_trc = AVCOL_TRC_SMPTE170M;
  if (a.format->oformat->flags & AVFMT_GLOBALHEADER) a.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (webm) {
    // Constant quality, and libvpx's fastest settings: it is far slower than libx264.
    a.codec->bit_rate = 0;
    check(av_opt_set(a.codec->priv_data, "deadline", "realtime", 0), where, "libvpx: deadline");
    check(av_opt_set(a.codec->priv_data, "cpu-used", "8", 0), where, "libvpx: cpu-used");
    check(av_opt_set(a.codec->priv_data, "row-mt", "1", 0), where, "libvpx: row-mt");
  } else {
    check(av_opt_set(a.codec->priv_data, "preset", o.preset.c_str(), 0), where,
          "libx264 refuses preset " + o.preset);
  }
  check(av_opt_set(a.codec->priv_data, "crf", std::to_string(o.crf).c_str(), 0), where,
        encoder + " refuses crf " + std::to_string(o.crf));
  check(avcodec_open2(a.codec, codec, nullptr), where, "cannot open " + encoder);
  check(avcodec_parameters_from_context(a.stream->codecpar, a.codec), where,
        "cannot copy the encoder's parameters");
  a.stream->time_base = a.codec->time_base;
  if (const int err = avio_open(&a.format->pb, temp.c_str(), AVIO_FLAG_WRITE); err < 0) {
    throw InputError(where + "cannot write: " + av_message(err));
  }
  AVDictionary* opts = nullptr;
  // MP4: the index first for browsers, and our own tags kept (the mov muxer drops unknown
  // keys without use_metadata_tags).
  if (!webm) {
    check(av_dict_set(&opts, "movflags", "+faststart+use_metadata_tags", 0), where,
          "out of memory for options");
  }
  const int err = avformat_write_header(a.format, &opts);
  av_dict_free(&opts);
  if (err < 0) throw InputError(where + "cannot write the header: " + av_message(err));
  // The muxer may change the stream's time base in write_header: packets are rescaled to it.
  a.frame = av_frame_alloc();
  if (a.frame == nullptr) internal(where, "out of memory for a frame");
  a.frame->format = AV_PIX_FMT_YUV420P;
  a.frame->width = width;
  a.frame->height = height;
  check(av_frame_get_buffer(a.frame, 0), where, "out of memory for a frame");
  a.packet = av_packet_alloc();
  if (a.packet == nullptr) internal(where, "out of memory for a packet");
}

MovieWriter::~MovieWriter() = default;  // without finish() the PendingFile removes the temporary

void MovieWriter::drain() {
  Av& a = *av_;
  const std::string where = file_.path().string() + ": ";
  for (;;) {
    const int r = avcodec_receive_packet(a.codec, a.packet);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    check(r, where, "encoding failed");
    // Every frame lasts 1/fps. Packets the encoder flushes at the end carry no duration; the
    // muxer would then give the last sample none and players would drop that frame.
    if (a.packet->duration == 0) a.packet->duration = 1;
    av_packet_rescale_ts(a.packet, a.codec->time_base, a.stream->time_base);
    a.packet->stream_index = a.stream->index;
    // A failed write is the output's (a full disk, a removed folder): the user's to fix.
    const int w = av_interleaved_write_frame(a.format, a.packet);
    if (w < 0) throw InputError(where + "cannot write: " + av_message(w));
  }
}

void MovieWriter::add(const YuvImage& img) {
  Av& a = *av_;
  const std::string where = file_.path().string() + ": ";
  if (img.width != width_ || img.height != height_) {
    internal(where, "a frame of " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                        " for a movie of " + std::to_string(width_) + "x" +
                        std::to_string(height_));
  }
  check(av_frame_make_writable(a.frame), where, "out of memory for a frame");
  const std::vector<std::uint8_t>* planes[3] = {&img.y, &img.u, &img.v};
  for (int p = 0; p < 3; ++p) {
    const int w = p == 0 ? width_ : width_ / 2, h = p == 0 ? height_ : height_ / 2;
    for (int y = 0; y < h; ++y) {
      std::memcpy(a.frame->data[p] + static_cast<std::ptrdiff_t>(y) * a.frame->linesize[p],
                  planes[p]->data() + static_cast<std::size_t>(y) * w, w);
    }
  }
  send();
}

void MovieWriter::send() {
  Av& a = *av_;
  a.frame->pts = frames_++;
  check(avcodec_send_frame(a.codec, a.frame), file_.path().string() + ": ", "encoding failed");
  drain();
}

void MovieWriter::finish() {
  if (finished_) return;
  Av& a = *av_;
  const std::string where = file_.path().string() + ": ";
  // Flush: the encoder holds frames back until it is sent no frame.
  check(avcodec_send_frame(a.codec, nullptr), where, "cannot flush the encoder");
  drain();
  if (const int r = av_write_trailer(a.format); r < 0) {
    throw InputError(where + "cannot write the trailer: " + av_message(r));
  }
  if (const int r = avio_closep(&a.format->pb); r < 0) {
    throw InputError(where + "cannot close: " + av_message(r));
  }
  file_.commit();
  finished_ = true;
}

Provenance read_movie_tags(const std::filesystem::path& path) {
  load_libav();
  AVFormatContext* format = nullptr;
  const std::string name = path.string();
  if (const int err = avformat_open_input(&format, name.c_str(), nullptr, nullptr); err < 0) {
    throw InputError(name + ": not a movie libavformat can read: " + av_message(err));
  }
  Provenance tags;
  const AVDictionaryEntry* e = nullptr;
  while ((e = av_dict_get(format->metadata, "", e, AV_DICT_IGNORE_SUFFIX)) != nullptr) {
    // Matroska (WebM) keeps tag names upper case.
    std::string key = e->key;
    for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    tags[key] = e->value;
  }
  avformat_close_input(&format);
  return tags;
}

}  // namespace flyer
