#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/error.h"
#include "model/development.h"
#include "model/genome_io.h"

namespace flyer::cli {

OptionTable validate_options() {
  OptionTable table("validate", "FILE...",
                    "Checks genome files: format, fields, ranges, controllers and the "
                    "viability of the developed creature.\nExit status 0 when all are "
                    "valid, 2 otherwise, with one line per problem on stderr.");
  return table;
}

int run_validate(int argc, char** argv) {
  const OptionTable table = validate_options();
  const Args r = table.parse(argc, argv);
  const auto files = r.positionals(1, 100000, "FILE... (genome files to check)");
  int bad = 0;
  for (const auto& file : files) {
    try {
      const Genome genome = read_genome_file(file);
      const CreatureModel model = develop(genome, load_species(genome.species));
      if (!model.viable) {
        for (const auto& p : model.problems) std::cerr << file << ": not viable: " << p << "\n";
        ++bad;
        continue;
      }
      std::cout << file << ": ok\n";
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  return bad == 0 ? 0 : 2;
}

}  // namespace flyer::cli
