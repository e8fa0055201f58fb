// A species preset (SPEC section 2): every range and constant the development, simulation and
// evolution need, read from a JSON file under assets/species/ so a user can add one.
#pragma once

#include <filesystem>
#include <string>

#include "core/range.h"

namespace flyer {

/// One species' ranges and constants. Ranges given as ratios are relative to the body length L
/// (or to the body radius R for the wing-root height), as in SPEC section 3.
struct Species {
  std::string name;  ///< "small", "medium", "heavy" or a user's own.
  /// The species file it was read from (absolute), empty for a built-in species. Not part of
  /// the species' text: a run keeps it beside, so its genomes can name the file.
  std::string file;
  Range mass_kg;                   ///< Allowed total mass (kg).
  int min_segments = 4;            ///< Fewest wing segments per wing.
  int max_segments = 10;           ///< Most wing segments per wing.
  Range body_length_m;             ///< Central body length L (m).
  Range body_radius_ratio;         ///< Body radius R as a fraction of L.
  Range segment_length_m;          ///< Wing segment length (m).
  double segment_radius_m = 0.01;  ///< Radius of wing segments and the wing root (m).
  Range psi_rad;                   ///< Neutral angle psi between parent and child (rad).
  Range frequency_hz;              ///< Wingbeat frequency 1/T (Hz).
  int min_control_points = 1;      ///< Fewest control points per controller.
  int max_control_points = 4;      ///< Most control points per controller.
  double time_step_s = 0.01;       ///< Simulation step (s).
  Range wing_loading_g_cm2;        ///< Wing loading range (g/cm^2), morphological errors.
  Range aspect_ratio;              ///< Aspect ratio range, morphological errors.
  double start_height_m = 10.0;    ///< H of eq. (14) (m).
  Range tail_radius_ratio;         ///< Tail radius as a fraction of L (ours: 0-1.5).
  Range wing_root_length_ratio;    ///< Wing-root length as a fraction of L (ours: 0.2-0.9).
  Range wing_root_height_ratio;    ///< wh as a fraction of R (SPEC: 0-2).
  Range wing_root_forward_ratio;   ///< wf as a fraction of L (SPEC: -0.4-0.4).
  double joint_range_rad = 1.5707963267948966;  ///< Controller scale and dihedral limit (rad).
  Range sweep_angle_deg;                        ///< Allowed angle between parent and segment (deg).
  double tail_spread_deg = 22.5;                ///< Opening angle of the tail fan (deg).
  double motor_gain_per_s = 20.0;     ///< Desired velocity per radian of angle error (1/s).
  double motor_max_torque_mgb = 5.0;  ///< Largest motor torque per joint, in units of m*g*b.
  int patches_per_membrane = 4;       ///< Aerodynamic patches per triangle (1 or 4^k).

  /// The wingbeat period range 1/f (s).
  Range cycle_period_s() const { return {1.0 / frequency_hz.hi, 1.0 / frequency_hz.lo}; }
};

/// The folder holding species/, creatures/ and fonts: $FLYER_ASSETS if set, else the source
/// tree's assets/ as configured at build time.
std::filesystem::path asset_dir();

/// Loads a species by name (looked up as asset_dir()/species/NAME.json) or by a path to a JSON
/// file. Throws InputError naming the file and field on any problem.
Species load_species(const std::string& name_or_path);

/// What a genome of this species names in its "species" field, so that every command finds
/// the species again: the built-in name, or the file's absolute path.
inline std::string genome_species_reference(const Species& s) {
  return s.file.empty() ? s.name : s.file;
}

/// Parses a species from JSON text; `source` names it in messages.
Species parse_species(const std::string& text, const std::string& source);

/// The species as the JSON text of a species file (parse_species reads it back exactly).
std::string species_to_text(const Species& species);

/// The letter that names a species' creatures like the article's: S, M, H (else its initial).
std::string species_prefix(const std::string& species);

}  // namespace flyer
