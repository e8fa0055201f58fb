// A run's config.json, as `evolve --resume` reads it when the run was killed before its first
// checkpoint (its "run" member is the whole evolution config).
#include "evolve/evolution.h"
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& text) {
    const Json j = parse_json(text, fuzz::kSource);
    const Json& run = j.is_object() && j.contains("run") ? j["run"] : j;
    const EvolutionConfig c = evolution_config_from_json(run, fuzz::kSource);
    fuzz::require(c.population() > 0, "a config read with an empty population");
  });
}
