// libavcodec, libavformat and libavutil (FFmpeg), loaded at run time by load_libav(): with
// their codecs' 130 libraries they cost a command 40 ms to load, so only one that writes or
// reads a movie loads them.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

/// The libav functions flyer calls, X(library, name). A call to one not listed here does not
/// link: flyer_video links no libav.
#define FLYER_LIBAV_FUNCTIONS(X)              \
  X(avutil, av_dict_free)                     \
  X(avutil, av_dict_get)                      \
  X(avutil, av_dict_set)                      \
  X(avutil, av_frame_alloc)                   \
  X(avutil, av_frame_free)                    \
  X(avutil, av_frame_get_buffer)              \
  X(avutil, av_frame_make_writable)           \
  X(avutil, av_log_set_level)                 \
  X(avutil, av_opt_set)                       \
  X(avutil, av_strerror)                      \
  X(avcodec, av_packet_alloc)                 \
  X(avcodec, av_packet_free)                  \
  X(avcodec, av_packet_rescale_ts)            \
  X(avcodec, avcodec_alloc_context3)          \
  X(avcodec, avcodec_find_encoder)            \
  X(avcodec, avcodec_find_encoder_by_name)    \
  X(avcodec, avcodec_free_context)            \
  X(avcodec, avcodec_open2)                   \
  X(avcodec, avcodec_parameters_from_context) \
  X(avcodec, avcodec_receive_packet)          \
  X(avcodec, avcodec_send_frame)              \
  X(avformat, av_interleaved_write_frame)     \
  X(avformat, av_write_trailer)               \
  X(avformat, avformat_alloc_output_context2) \
  X(avformat, avformat_close_input)           \
  X(avformat, avformat_free_context)          \
  X(avformat, avformat_new_stream)            \
  X(avformat, avformat_open_input)            \
  X(avformat, avformat_write_header)          \
  X(avformat, avio_closep)                    \
  X(avformat, avio_open)

namespace flyer {

// Each function as a pointer of the same name and type in namespace flyer, which hides the
// C declaration for code inside the namespace: null until load_libav().
#define FLYER_LIBAV_DECLARE(library, name) inline decltype(&::name) name = nullptr;
FLYER_LIBAV_FUNCTIONS(FLYER_LIBAV_DECLARE)
#undef FLYER_LIBAV_DECLARE

/// Loads the three libraries of the versions flyer was built with (libavcodec.so.59 for
/// FFmpeg 5.1) and fills the pointers above; once per process, safe from any thread. Throws
/// std::runtime_error naming the library or function it lacks.
void load_libav();

}  // namespace flyer
