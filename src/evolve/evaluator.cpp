#include "evolve/evaluator.h"

#include <cmath>

#include "model/genome_io.h"

namespace flyer {

Json eval_context_to_json(const EvalContext& c) {
  return {{"species", species_to_text(c.species)}, {"options", eval_options_to_json(c.options)}};
}

EvalContext eval_context_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  EvalContext c;
  const auto species = r.string(j, "", "species");
  const Json* options = r.object(j, "", "options");
  r.throw_if_problems();
  c.species = parse_species(*species, source + " (species)");
  c.options = eval_options_from_json(*options, source + " (options)");
  return c;
}

Json eval_task_to_json(const EvalTask& t) {
  // JSON has no infinity: "no threshold" travels as null.
  return {{"genome", genome_to_json(t.genome)},
          {"early_threshold", std::isfinite(t.early_threshold) ? Json(t.early_threshold) : Json()}};
}

EvalTask eval_task_from_json(const Json& j, const Species& species, const std::string& source) {
  FieldReader r(source);
  EvalTask t;
  const Json* g = r.object(j, "", "genome");
  if (j.is_object() && j.contains("early_threshold") && !j["early_threshold"].is_null()) {
    t.early_threshold = r.number(j, "", "early_threshold").value_or(t.early_threshold);
  }
  r.throw_if_problems();
  t.genome = parse_genome(g->dump(), source + " (genome)", species);
  return t;
}

EvalResult run_task(const EvalContext& context, const EvalTask& task) {
  return evaluate_genome(task.genome, context.species, context.options, task.early_threshold);
}

}  // namespace flyer
