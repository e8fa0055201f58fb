#include "test_helpers.h"

#include <unistd.h>

#include "model/development.h"
#include "model/genome_io.h"

namespace flyer::test {

std::filesystem::path creature_path(const std::string& species, const std::string& name) {
  return std::filesystem::path(FLYER_ASSETS_DIR) / "creatures" / species / (name + ".json");
}

CreatureModel shipped_creature(const std::string& species, const std::string& name) {
  const Genome g = read_genome_file(creature_path(species, name));
  return develop(g, load_species(g.species));
}

std::filesystem::path data_path(const std::string& relative) {
  return std::filesystem::path(FLYER_TEST_DATA) / relative;
}

CreatureModel data_creature(const std::string& genome_file) {
  const Genome g = read_genome_file(data_path("genomes/" + genome_file));
  return develop(g, load_species(g.species));
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("flyer_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Genome sample_genome() {
  Genome g;
  g.name = "sample";
  g.species = "medium";
  g.body_length = 0.4;
  g.body_radius_ratio = 0.15;
  g.root_length = 0.2;
  g.root_height = 0.05;
  g.root_forward = 0.02;
  g.tail_radius = 0.15;
  g.cycle_period = 0.4;
  g.mutation_rate = 0.5;
  SegmentGene a;
  a.length = 0.3;
  a.ap = 1;
  a.psi = 1.2;
  a.joint = JointType::kDihedral;
  a.dihedral = {{0.6, 0.0}, {-0.4, 0.5}};
  SegmentGene b;
  b.length = 0.25;
  b.ap = 0;
  b.psi = 0.6;
  b.joint = JointType::kBoth;
  b.dihedral = {{0.2, 0.1}};
  b.sweep = {{-0.3, 0.25}, {0.3, 0.75}};
  SegmentGene c;
  c.length = 0.2;
  c.ap = 1;
  c.psi = 0.9;
  c.joint = JointType::kSweep;
  c.sweep = {{0.1, 0.0}, {-0.1, 0.3}, {0.05, 0.6}};
  SegmentGene d = a;
  // The planform of the hand-computed genome of test_development.cpp (viable).
  a.length = 0.3, a.ap = 1, a.psi = 1.2;
  b.length = 0.25, b.ap = 0, b.psi = 0.3;
  c.length = 0.2, c.ap = 1, c.psi = 1.4;
  d.length = 0.15, d.ap = 0, d.psi = 0.5;
  g.segments = {a, b, c, d};
  return g;
}

}  // namespace flyer::test
