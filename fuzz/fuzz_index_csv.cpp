// A batch render's index.csv and its shards' parts, as `batch-render --merge-index` reads
// them; rows written back read back the same.
#include "fuzz/fuzz_reader.h"
#include "jobs/index.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flyer;
  return fuzz::check_reader(data, size, [](const std::string& text) {
    const std::vector<IndexRow> rows = parse_index_csv(text, fuzz::kSource);
    const std::string again = index_csv(rows);
    fuzz::require(index_csv(parse_index_csv(again, fuzz::kSource)) == again,
                  "a written index does not read back to the same text");
  });
}
