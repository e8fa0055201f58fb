// The provenance tags of what flyer renders from a flight (docs/FORMATS.md): the creature, its
// species, the genome's hash, the flyer version and the render options of that output.
#pragma once

#include "recording/recording.h"
#include "render/filmstrip.h"
#include "render/render_job.h"
#include "render/video/image.h"

namespace flyer {

/// Tags of a movie of `r` rendered with `o`: flyer_creature, flyer_species,
/// flyer_genome_fnv1a (FNV-1a of the genome document, compact JSON), flyer_version (git
/// describe at build time) and flyer_render (size, frame rate, camera, flight length,
/// playback, anti-aliasing, trails, text line, shadow, ghost).
Provenance render_provenance(const FlightRecording& r, const RenderOptions& o);

/// Tags of a still of `r` at `t` s: flyer_render names the time instead of a frame rate,
/// a length and a playback.
Provenance still_provenance(const FlightRecording& r, const RenderOptions& o, double t);

/// Tags of a film strip of `r`: flyer_render gives the panels, their spacing and first one.
Provenance filmstrip_provenance(const FlightRecording& r, const FilmstripOptions& o);

}  // namespace flyer
