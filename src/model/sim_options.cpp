#include "model/sim_options.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace flyer {

int SimOptions::step_count(double dt) const {
  return static_cast<int>(std::llround(seconds / dt));
}

namespace {

Json vec_json(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

Vec3 vec_from(FieldReader& r, const Json& obj, const std::string& path, const std::string& key) {
  const Json* v = r.member(obj, path, key);
  if (v == nullptr) return Vec3::Zero();
  if (!v->is_array() || v->size() != 3) {
    r.problem(join_path(path, key), "expected [x, y, z]");
    return Vec3::Zero();
  }
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!(*v)[i].is_number() || !std::isfinite((*v)[i].get<double>())) {
      r.problem(join_path(path, key), "expected three finite numbers");
      return Vec3::Zero();
    }
    out[i] = (*v)[i].get<double>();
  }
  return out;
}

bool boolean(FieldReader& r, const Json& obj, const std::string& key,
             const std::string& path = "") {
  const Json* v = r.member(obj, path, key);
  if (v == nullptr) return false;
  if (!v->is_boolean()) r.problem(join_path(path, key), "expected true or false");
  return v->is_boolean() && v->get<bool>();
}

}  // namespace

StepTerms step_terms(Integrator integrator) {
  StepTerms t;
  if (integrator != Integrator::kExplicit) {
    t.erp = 1.0;
    t.midstep_forces = integrator == Integrator::kMidpoint;
  }
  return t;
}

void put_step_fields(Json& j, const StepFields& f) {
  // Written only when not the first runs' values, so that a flight at one sub-step with the
  // Euler servo and the explicit step is stored exactly as before these existed; a file
  // without a key was flown (or evolved) that way.
  if (f.substeps != 1) j["substeps"] = f.substeps == 0 ? Json("auto") : Json(f.substeps);
  if (f.servo != Servo::kEuler) j["servo"] = enum_name(kServoNames, f.servo);
  if (f.integrator != Integrator::kExplicit) {
    j["integrator"] = enum_name(kIntegratorNames, f.integrator);
  }
}

StepFields read_step_fields(FieldReader& r, const Json& j) {
  StepFields f{1, Servo::kEuler, Integrator::kExplicit};
  if (!j.is_object()) return f;
  if (j.contains("substeps")) {
    const Json& v = j["substeps"];
    const bool whole = v.is_number_integer() || v.is_number_unsigned();
    const long long n = whole ? v.get<long long>() : 0;
    if (v.is_string() && v.get<std::string>() == "auto") {
      f.substeps = 0;
    } else if (whole && n >= 1 && n <= kMaxSubsteps) {
      f.substeps = static_cast<int>(n);
    } else {
      r.problem("substeps",
                "expected \"auto\" or a whole number from 1 to " + std::to_string(kMaxSubsteps));
    }
  }
  if (j.contains("servo")) {
    if (auto s = r.choice(j, "", "servo", kServoNames)) f.servo = *s;
  }
  if (j.contains("integrator")) {
    if (auto s = r.choice(j, "", "integrator", kIntegratorNames)) f.integrator = *s;
  }
  return f;
}

Json sim_options_to_json(const SimOptions& o) {
  Json j;
  j["seconds"] = o.seconds;
  j["stepper"] = enum_name(kStepperNames, o.stepper);
  j["quick_iterations"] = o.quick_iterations;
  j["gravity"] = o.gravity;
  j["aerodynamics"] = o.aerodynamics;
  j["motors"] = o.motors;
  j["wind"] = vec_json(o.wind);
  j["start_altitude"] = o.start_altitude ? Json(*o.start_altitude) : Json();
  j["start_speed"] = o.start_speed ? Json(*o.start_speed) : Json();
  if (o.start_bank_deg != 0.0) j["start_bank_deg"] = o.start_bank_deg;  // absent: level
  Json imps = Json::array();
  for (const Impulse& i : o.impulses) {
    imps.push_back({{"kind", i.kind == Impulse::Kind::kTorque ? "torque" : "force"},
                    {"start_step", i.start_step},
                    {"steps", i.steps},
                    {"value", vec_json(i.value)},
                    {"frame", i.body_frame ? "body" : "world"}});
  }
  j["impulses"] = imps;
  j["max_speed"] = o.max_speed;
  put_step_fields(j, {o.substeps, o.servo, o.integrator});
  if (o.terms) {
    j["terms"] = {{"midstep_forces", o.terms->midstep_forces},
                  {"erp", o.terms->erp},
                  {"finite_rotation", o.terms->finite_rotation},
                  {"project_joints", o.terms->project_joints},
                  {"gyroscopic", o.terms->gyroscopic}};
  }
  if (o.hold_aero) j["hold_aero"] = true;
  if (o.hold_motors) j["hold_motors"] = true;
  return j;
}

SimOptions sim_options_from_json(const Json& j, const std::string& source) {
  FieldReader r(source);
  SimOptions o;
  o.seconds = r.number_in(j, "", "seconds", {0.0, 1e7}).value_or(0.0);
  o.stepper = r.choice(j, "", "stepper", kStepperNames).value_or(Stepper::kWorldStep);
  o.quick_iterations = static_cast<int>(r.integer(j, "", "quick_iterations").value_or(20));
  o.gravity = boolean(r, j, "gravity");
  o.aerodynamics = boolean(r, j, "aerodynamics");
  o.motors = boolean(r, j, "motors");
  o.wind = vec_from(r, j, "", "wind");
  for (const char* key : {"start_altitude", "start_speed"}) {
    if (j.is_object() && j.contains(key) && !j[key].is_null()) {
      auto& field = std::string(key) == "start_altitude" ? o.start_altitude : o.start_speed;
      field = r.number(j, "", key);
    }
  }
  if (j.is_object() && j.contains("start_bank_deg")) {
    o.start_bank_deg = r.number_in(j, "", "start_bank_deg", {-90.0, 90.0}).value_or(0.0);
  }
  if (const Json* imps = r.member(j, "", "impulses"); imps != nullptr && imps->is_array()) {
    for (std::size_t k = 0; k < imps->size(); ++k) {
      const Json& ji = (*imps)[k];
      const std::string p = "impulses[" + std::to_string(k) + "]";
      Impulse i;
      const auto kind = r.string(ji, p, "kind");
      i.kind = kind && *kind == "force" ? Impulse::Kind::kForce : Impulse::Kind::kTorque;
      i.start_step = static_cast<int>(r.integer(ji, p, "start_step").value_or(0));
      i.steps = static_cast<int>(r.integer(ji, p, "steps").value_or(0));
      i.value = vec_from(r, ji, p, "value");
      const auto frame = r.string(ji, p, "frame");
      i.body_frame = !frame || *frame != "world";
      o.impulses.push_back(i);
    }
  }
  o.max_speed = r.number_in(j, "", "max_speed", {0.0, 1e12}).value_or(1000.0);
  const StepFields step = read_step_fields(r, j);
  o.substeps = step.substeps;
  o.servo = step.servo;
  o.integrator = step.integrator;
  if (const Json* t = j.is_object() && j.contains("terms") ? r.object(j, "", "terms") : nullptr) {
    StepTerms terms;
    terms.midstep_forces = boolean(r, *t, "midstep_forces", "terms");
    terms.erp = r.number_in(*t, "terms", "erp", {0.0, 1.0}).value_or(0.2);
    terms.finite_rotation = boolean(r, *t, "finite_rotation", "terms");
    terms.project_joints = boolean(r, *t, "project_joints", "terms");
    terms.gyroscopic = boolean(r, *t, "gyroscopic", "terms");
    o.terms = terms;
  }
  for (const char* key : {"hold_aero", "hold_motors"}) {
    if (j.is_object() && j.contains(key)) {
      (std::string(key) == "hold_aero" ? o.hold_aero : o.hold_motors) = boolean(r, j, key);
    }
  }
  r.throw_if_problems();
  return o;
}

Vec3 parse_vec3(const std::string& text, const std::string& what) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  const InputError error(what + ": \"" + text + "\" is not X,Y,Z (three finite numbers)");
  if (parts.size() != 3) throw error;
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    try {
      std::size_t used = 0;
      v[i] = std::stod(parts[i], &used);
      if (used != parts[i].size() || !std::isfinite(v[i])) throw error;
    } catch (const std::logic_error&) {
      throw error;
    }
  }
  return v;
}

Impulse parse_impulse(const std::string& text) {
  const std::string what = "--impulse";
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ':')) parts.push_back(part);
  auto fail = [&]() -> Impulse {
    throw InputError(what + ": \"" + text +
                     "\" is not torque|force:STEP:COUNT:X,Y,Z[:body|world] (STEP >= 0, "
                     "COUNT >= 1)");
  };
  if (parts.size() != 4 && parts.size() != 5) return fail();
  Impulse i;
  if (parts[0] == "torque") {
    i.kind = Impulse::Kind::kTorque;
  } else if (parts[0] == "force") {
    i.kind = Impulse::Kind::kForce;
  } else {
    return fail();
  }
  try {
    std::size_t used = 0;
    i.start_step = std::stoi(parts[1], &used);
    if (used != parts[1].size()) return fail();
    i.steps = std::stoi(parts[2], &used);
    if (used != parts[2].size()) return fail();
  } catch (const std::exception&) {
    return fail();
  }
  if (i.start_step < 0 || i.steps < 1) return fail();
  i.value = parse_vec3(parts[3], what);
  if (parts.size() == 5) {
    if (parts[4] == "world") {
      i.body_frame = false;
    } else if (parts[4] != "body") {
      return fail();
    }
  }
  return i;
}

}  // namespace flyer
