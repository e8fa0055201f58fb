// Genome JSON version 1 (SPEC section 3): reading with full validation, writing bit-exactly.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/json_fields.h"
#include "model/genome.h"
#include "model/species.h"

namespace flyer {

/// Every problem of `genome` against `species`'s ranges and the controller rules of SPEC
/// sections 3 and 5, one line each, prefixed by `source`. Empty when the genome is valid.
std::vector<std::string> genome_problems(const Genome& genome, const Species& species,
                                         const std::string& source = "genome");

/// Parses and validates a genome. The species named in the file is loaded with load_species().
/// Throws InputError listing every problem (one line each); never returns a partial genome.
Genome parse_genome(const std::string& text, const std::string& source);

/// As parse_genome, but validates against the given species instead of the one named.
Genome parse_genome(const std::string& text, const std::string& source, const Species& species);

/// Reads and validates a genome file.
Genome read_genome_file(const std::filesystem::path& path);

/// The JSON document of a genome, fields in the order of SPEC section 3. `meta` (if not null)
/// is written as a "meta" member: free-form annotations (fitness, origin) readers ignore.
Json genome_to_json(const Genome& genome, const Json& meta = Json());

/// The genome as JSON text (indented, newline-terminated), doubles in shortest round-trip form.
std::string genome_to_text(const Genome& genome, const Json& meta = Json());

/// Writes a genome file atomically.
void write_genome_file(const std::filesystem::path& path, const Genome& genome,
                       const Json& meta = Json());

}  // namespace flyer
