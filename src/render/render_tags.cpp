#include "render/render_tags.h"

#include <cstdio>
#include <string>

#include "core/hash.h"
#include "core/version.h"

namespace flyer {
namespace {

Provenance tags(const FlightRecording& r, const std::string& render) {
  char genome[17];
  std::snprintf(genome, sizeof genome, "%016llx",
                static_cast<unsigned long long>(fnv1a(r.genome.dump())));
  return {{"flyer_creature", r.name.empty() ? "creature" : r.name},
          {"flyer_species", r.species},
          {"flyer_genome_fnv1a", genome},
          {"flyer_version", flyer_build_version()},
          {"flyer_render", render}};
}

// What a movie and a still have in common, after their own first words.
std::string look(const RenderOptions& o) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "aa %s, trails %g s, hud %s, shadow %s%s",
                anti_aliasing_name(o.aa), o.trail_seconds, o.hud ? "on" : "off",
                o.shadow ? "on" : "off", o.ghost != nullptr ? ", ghost" : "");
  return buf;
}

}  // namespace

Provenance render_provenance(const FlightRecording& r, const RenderOptions& o) {
  char buf[160];
  const double rest = (r.time.empty() ? 0.0 : r.time.back()) - o.start_s;
  char from[48] = "";
  if (o.start_s > 0) std::snprintf(from, sizeof from, " from %g s", o.start_s);
  std::snprintf(buf, sizeof buf, "%dx%d, %d fps, %s camera, %g s of flight%s, playback %g, ",
                o.width, o.height, o.fps, camera_mode_name(o.camera),
                o.seconds > 0 ? o.seconds : rest, from, o.playback);
  return tags(r, buf + look(o));
}

Provenance still_provenance(const FlightRecording& r, const RenderOptions& o, double t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%dx%d still at t = %g s, %s camera, ", o.width, o.height, t,
                camera_mode_name(o.camera));
  return tags(r, buf + look(o));
}

Provenance filmstrip_provenance(const FlightRecording& r, const FilmstripOptions& o) {
  char spacing[64];
  if (o.interval_s > 0) {
    std::snprintf(spacing, sizeof spacing, "every %g s", o.interval_s);
  } else {
    std::snprintf(spacing, sizeof spacing, "every %d steps", o.every);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "film strip of %d panels %dx%d, %s from step %d, %s camera, aa %s, labels %s%s",
                o.count, o.panel_width, o.panel_height, spacing, o.start,
                camera_mode_name(o.camera), anti_aliasing_name(o.aa), o.labels ? "on" : "off",
                o.ghost != nullptr ? ", ghost" : "");
  return tags(r, buf);
}

}  // namespace flyer
