# Mesa (with LLVM) and libav are loaded when a command first draws or writes or reads a movie,
# not at start: a command that only flies loads neither. The dynamic loader says what it loads
# (LD_DEBUG=files, on stderr).
source "$(dirname "$0")/lib.sh"
loads() { grep -q "file=$1" err.txt; }

LD_DEBUG=files expect_status 0 "$FLYER" simulate "$CREATURES/medium/flapper.json" --seconds 1 \
  --out flight.rec
loads libode || fail "the loader's trace names no libode: $(head -3 err.txt)"
loads libOSMesa && fail "simulate loaded libOSMesa"
loads libavcodec && fail "simulate loaded libavcodec"
LD_DEBUG=files expect_status 0 "$FLYER" validate "$CREATURES/medium/flapper.json"
loads libOSMesa && fail "validate loaded libOSMesa"

# A still draws (Mesa) and writes a PNG (stb), no movie.
LD_DEBUG=files expect_status 0 "$FLYER" render flight.rec --still still.png --at 0.5
loads libOSMesa || fail "render --still did not load libOSMesa"
loads libavcodec && fail "render --still loaded libavcodec"
[ -s still.png ] || fail "no still.png"
# A movie loads both, once each, and is a movie.
LD_DEBUG=files expect_status 0 "$FLYER" render flight.rec --out flight.mp4 --width 320 \
  --height 240
[ "$(grep -c 'file=libOSMesa.so.8 \[0\];  dynamically loaded' err.txt)" = 1 ] ||
  fail "libOSMesa not loaded once: $(grep 'file=libOSMesa' err.txt)"
[ "$(grep -c 'file=libavformat.so.[0-9]* \[0\];  dynamically loaded' err.txt)" = 1 ] ||
  fail "libavformat not loaded once: $(grep 'file=libavformat' err.txt)"
# Reading a movie's tags loads libav, not Mesa.
LD_DEBUG=files expect_status 0 "$FLYER" info flight.mp4
loads libavformat || fail "info on a movie did not load libavformat"
loads libOSMesa && fail "info on a movie loaded libOSMesa"
contains out.txt "flyer_render:"
echo ok
