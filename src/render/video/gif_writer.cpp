#include "render/video/gif_writer.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/video/libav.h"

namespace flyer {
namespace {

constexpr int kColours = 1 << 15;

int channel(int colour, int c) {
  return (colour >> (10 - 5 * c)) & 31;
}
std::uint8_t expand(double c5) {
  return static_cast<std::uint8_t>(std::clamp(c5 * 255.0 / 31.0 + 0.5, 0.0, 255.0));
}

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// A GIF's data sub-blocks: a length byte (1-255) and that many bytes each, ended by a zero.
std::string sub_blocks(const std::string& text) {
  std::string out;
  for (std::size_t at = 0; at < text.size(); at += 255) {
    const std::size_t n = std::min<std::size_t>(255, text.size() - at);
    out += static_cast<char>(n);
    out += text.substr(at, n);
  }
  out += '\0';
  return out;
}

// Puts a comment extension with `tags` before the trailer byte (0x3B) libav's muxer ended
// the file with: comments may stand between any two blocks.
void append_comment(const std::filesystem::path& path, const Provenance& tags,
                    const std::string& where) {
  std::string text;
  for (const auto& [k, v] : tags) text += k + "=" + v + "\n";
  const std::string block = "\x21\xFE" + sub_blocks(text) + "\x3B";
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (f == nullptr) throw InputError(where + "cannot reopen to tag it");
  bool ok = std::fseek(f, -1, SEEK_END) == 0 && std::fgetc(f) == 0x3B &&
            std::fseek(f, -1, SEEK_END) == 0 &&
            std::fwrite(block.data(), 1, block.size(), f) == block.size();
  ok = std::fclose(f) == 0 && ok;
  if (!ok) throw InputError(where + "cannot write its tags");
}

}  // namespace

GifPalette median_cut_palette(const std::vector<std::uint32_t>& histogram) {
  struct Entry {
    int colour;
    std::uint32_t count;
  };
  std::vector<Entry> colours;
  for (int c = 0; c < kColours; ++c) {
    if (histogram[c] > 0) colours.push_back({c, histogram[c]});
  }
  if (colours.empty()) colours.push_back({0, 1});
  struct Box {
    std::size_t begin, end;
  };
  auto range = [&](const Box& b, int ch) {
    int lo = 31, hi = 0;
    for (std::size_t i = b.begin; i < b.end; ++i) {
      lo = std::min(lo, channel(colours[i].colour, ch));
      hi = std::max(hi, channel(colours[i].colour, ch));
    }
    return hi - lo;
  };
  std::vector<Box> boxes = {{0, colours.size()}};
  while (boxes.size() < 256) {
    // The box spanning the most, split at the pixel-weighted median of its widest channel.
    int best = -1, best_range = 0, best_channel = 0;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      if (boxes[k].end - boxes[k].begin < 2) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const int r = range(boxes[k], ch);
        if (r > best_range) {
          best = static_cast<int>(k);
          best_range = r;
          best_channel = ch;
        }
      }
    }
    if (best < 0) break;
    const Box b = boxes[best];
    std::sort(colours.begin() + b.begin, colours.begin() + b.end,
              [&](const Entry& x, const Entry& y) {
                return channel(x.colour, best_channel) < channel(y.colour, best_channel) ||
                       (channel(x.colour, best_channel) == channel(y.colour, best_channel) &&
                        x.colour < y.colour);
              });
    std::uint64_t total = 0, half = 0;
    for (std::size_t i = b.begin; i < b.end; ++i) total += colours[i].count;
    std::size_t cut = b.begin + 1;
    for (std::size_t i = b.begin; i + 1 < b.end; ++i) {
      half += colours[i].count;
      cut = i + 1;
      if (2 * half >= total) break;
    }
    boxes[best] = {b.begin, cut};
    boxes.push_back({cut, b.end});
  }
  GifPalette p;
  for (const Box& b : boxes) {
    double sum[3] = {0, 0, 0}, n = 0;
    for (std::size_t i = b.begin; i < b.end; ++i) {
      for (int ch = 0; ch < 3; ++ch)
        sum[ch] += double(channel(colours[i].colour, ch)) * colours[i].count;
      n += colours[i].count;
    }
    for (int ch = 0; ch < 3; ++ch) p.rgb.push_back(expand(sum[ch] / n));
  }
  const int entries = static_cast<int>(boxes.size());
  p.nearest.resize(kColours);
  for (int c = 0; c < kColours; ++c) {
    int best = 0, best_d = 1 << 30;
    for (int e = 0; e < entries; ++e) {
      int d = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const int diff = int(expand(channel(c, ch))) - int(p.rgb[3 * e + ch]);
        d += diff * diff;
      }
      if (d < best_d) {
        best_d = d;
        best = e;
      }
    }
    p.nearest[c] = static_cast<std::uint8_t>(best);
  }
  return p;
}

GifWriter::GifWriter(const std::filesystem::path& path, int width, int height, int fps,
                     const Provenance& tags)
    : file_(path),
      width_(width),
      height_(height),
      fps_(fps),
      tags_(tags),
      histogram_(kColours, 0),
      row_(width) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535) {
    throw InputError(path.string() + ": a GIF needs dimensions from 1 to 65535");
  }
  store_ = std::tmpfile();
  if (store_ == nullptr) throw std::runtime_error("no temporary file for the GIF's frames");
}

GifWriter::~GifWriter() {
  if (store_ != nullptr) std::fclose(store_);
}

void GifWriter::add(const Image& img) {
  if (img.width != width_ || img.height != height_) {
    throw std::runtime_error("a frame of another size for the GIF");
  }
  for (int y = 0; y < height_; ++y) {
    const int src = img.bottom_up ? height_ - 1 - y : y;
    const std::uint8_t* p = &img.rgba[static_cast<std::size_t>(src) * width_ * 4];
    for (int x = 0; x < width_; ++x, p += 4) {
      const int c = ((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3);
      ++histogram_[c];
      row_[x] = static_cast<std::uint16_t>(c);
    }
    if (std::fwrite(row_.data(), 2, width_, store_) != static_cast<std::size_t>(width_)) {
      throw InputError(file_.path().string() +
                       ": no room for the GIF's frames in the temporary folder");
    }
  }
  ++frames_;
}

std::uintmax_t GifWriter::finish() {
  const std::string where = file_.path().string() + ": ";
  const GifPalette palette = median_cut_palette(histogram_);
  std::rewind(store_);
  load_libav();
  av_log_set_level(AV_LOG_ERROR);
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  struct Cleanup {
    AVFormatContext*& f;
    AVCodecContext*& c;
    AVFrame*& fr;
    AVPacket*& p;
    ~Cleanup() {
      av_packet_free(&p);
      av_frame_free(&fr);
      avcodec_free_context(&c);
      if (f != nullptr) {
        if (f->pb != nullptr) avio_closep(&f->pb);
        avformat_free_context(f);
      }
    }
  } cleanup{format, codec, frame, packet};
  auto check = [&](int code, const char* what) {
    if (code < 0) throw std::runtime_error(where + what + ": " + av_error(code));
  };
  const std::string temp = file_.temp_path().string();
  check(avformat_alloc_output_context2(&format, nullptr, "gif", temp.c_str()), "GIF container");
  const AVCodec* gif = avcodec_find_encoder(AV_CODEC_ID_GIF);
  if (gif == nullptr) throw std::runtime_error(where + "libavcodec has no GIF encoder");
  AVStream* stream = avformat_new_stream(format, nullptr);
  codec = avcodec_alloc_context3(gif);
  if (stream == nullptr || codec == nullptr) throw std::runtime_error(where + "out of memory");
  codec->width = width_;
  codec->height = height_;
  codec->pix_fmt = AV_PIX_FMT_PAL8;
  codec->time_base = AVRational{1, fps_};
  codec->framerate = AVRational{fps_, 1};
  check(avcodec_open2(codec, gif, nullptr), "cannot open the GIF encoder");
  check(avcodec_parameters_from_context(stream->codecpar, codec), "GIF parameters");
  stream->time_base = codec->time_base;
  if (const int err = avio_open(&format->pb, temp.c_str(), AVIO_FLAG_WRITE); err < 0) {
    throw InputError(where + "cannot write: " + av_error(err));
  }
  if (const int err = avformat_write_header(format, nullptr); err < 0) {
    throw InputError(where + "cannot write the GIF header: " + av_error(err));
  }
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (frame == nullptr || packet == nullptr) throw std::runtime_error(where + "out of memory");
  frame->format = AV_PIX_FMT_PAL8;
  frame->width = width_;
  frame->height = height_;
  check(av_frame_get_buffer(frame, 0), "out of memory for a frame");
  auto drain = [&] {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "GIF encoding failed");
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format, packet); w < 0) {
        throw InputError(where + "cannot write: " + av_error(w));
      }
    }
  };
  for (long long n = 0; n < frames_; ++n) {
    check(av_frame_make_writable(frame), "out of memory for a frame");
    auto* pal = reinterpret_cast<std::uint32_t*>(frame->data[1]);
    for (int e = 0; e < 256; ++e) {
      const std::size_t k = 3 * static_cast<std::size_t>(e);
      pal[e] = k + 2 < palette.rgb.size()
                   ? 0xff000000u | (std::uint32_t(palette.rgb[k]) << 16) |
                         (std::uint32_t(palette.rgb[k + 1]) << 8) | palette.rgb[k + 2]
                   : 0xff000000u;
    }
    for (int y = 0; y < height_; ++y) {
      if (std::fread(row_.data(), 2, width_, store_) != static_cast<std::size_t>(width_)) {
        throw std::runtime_error(where + "the GIF's frames could not be read back");
      }
      std::uint8_t* dst = frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0];
      for (int x = 0; x < width_; ++x) dst[x] = palette.nearest[row_[x]];
    }
    frame->pts = n;
    check(avcodec_send_frame(codec, frame), "GIF encoding failed");
    drain();
  }
  check(avcodec_send_frame(codec, nullptr), "cannot flush the GIF encoder");
  drain();
  if (const int r = av_write_trailer(format); r < 0) {
    throw InputError(where + "cannot write the trailer: " + av_error(r));
  }
  if (const int r = avio_closep(&format->pb); r < 0) {
    throw InputError(where + "cannot close: " + av_error(r));
  }
  if (!tags_.empty()) append_comment(file_.temp_path(), tags_, where);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file_.temp_path(), ec);
  file_.commit();
  return ec ? 0 : size;
}

Provenance read_gif_tags(const std::filesystem::path& path) {
  return parse_gif_tags(read_file(path), path.string());
}

Provenance parse_gif_tags(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 13 ||
      (bytes.compare(0, 6, "GIF89a") != 0 && bytes.compare(0, 6, "GIF87a") != 0)) {
    throw InputError(name + ": not a GIF image");
  }
  auto byte = [&](std::size_t at) -> unsigned {
    if (at >= bytes.size()) throw InputError(name + ": a truncated GIF");
    return static_cast<unsigned char>(bytes[at]);
  };
  // Skips a colour table when `packed` says there is one; returns the position after it.
  auto table = [](std::size_t at, unsigned packed) {
    return (packed & 0x80) != 0 ? at + 3 * (std::size_t{2} << (packed & 7)) : at;
  };
  // Reads sub-blocks from `at`; returns the position after their zero and their bytes.
  auto blocks = [&](std::size_t at, std::string* data) {
    for (unsigned n; (n = byte(at)) != 0; at += 1 + n) {
      if (at + 1 + n > bytes.size()) throw InputError(name + ": a truncated GIF");
      if (data != nullptr) data->append(bytes, at + 1, n);
    }
    return at + 1;
  };
  Provenance tags;
  for (std::size_t at = table(13, byte(10));;) {
    const unsigned kind = byte(at);
    if (kind == 0x3B) break;  // the trailer
    if (kind == 0x21) {       // an extension: its label, then sub-blocks
      std::string text;
      const bool comment = byte(at + 1) == 0xFE;
      at = blocks(at + 2, comment ? &text : nullptr);
      for (std::size_t line = 0; line < text.size();) {
        std::size_t end = text.find('\n', line);
        if (end == std::string::npos) end = text.size();
        const std::size_t eq = text.find('=', line);
        if (eq < end) tags[text.substr(line, eq - line)] = text.substr(eq + 1, end - eq - 1);
        line = end + 1;
      }
    } else if (kind == 0x2C) {  // an image: descriptor, local table, LZW code size, data
      at = blocks(table(at + 10, byte(at + 9)) + 1, nullptr);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", kind);
      throw InputError(name + ": not a well-formed GIF (a block " + hex + " where none can be)");
    }
  }
  return tags;
}

}  // namespace flyer
