#include "jobs/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "core/version.h"
#include "evolve/checkpoint.h"
#include "evolve/evolution.h"
#include "jobs/batch_render.h"
#include "jobs/figures.h"
#include "model/species.h"

namespace flyer {
namespace {

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Writes `text` to `path` only when it differs from what is there, counting both.
bool write_if_changed(const std::filesystem::path& path, const std::string& text,
                      ReportResult& result) {
  const bool wrote = write_file_if_changed(path, text);
  ++(wrote ? result.files_written : result.files_unchanged);
  return wrote;
}

// Whether `inner` is `outer` or lies inside it (both made absolute and normal).
bool inside(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  const auto a = std::filesystem::weakly_canonical(std::filesystem::absolute(inner));
  const auto b = std::filesystem::weakly_canonical(std::filesystem::absolute(outer));
  auto i = a.begin();
  for (auto j = b.begin(); j != b.end(); ++j, ++i) {
    if (j->empty()) continue;  // a trailing separator
    if (i == a.end() || *i != *j) return false;
  }
  return true;
}

std::string page(const std::string& title, const std::string& body,
                 const std::string& scripts = "") {
  return "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
         html(title) +
         "</title>\n<link rel=\"stylesheet\" href=\"report.css\">\n</head><body>\n<p class=\"nav\">"
         "<a href=\"index.html\">flyer report</a></p>\n<h1>" +
         html(title) + "</h1>\n" + body + "<p class=\"foot\">flyer " + html(flyer_build_version()) +
         "</p>\n" + scripts + "</body></html>\n";
}

// A table of CSV rows (the first the header), columns picked by name.
std::string table(const std::vector<std::vector<std::string>>& rows,
                  const std::vector<std::pair<std::string, std::string>>& columns) {
  if (rows.empty()) return "<p>No creatures.</p>\n";
  std::map<std::string, std::size_t> at;
  for (std::size_t k = 0; k < rows[0].size(); ++k) at[rows[0][k]] = k;
  std::string out = "<table>\n<tr>";
  for (const auto& [key, label] : columns) out += "<th>" + html(label) + "</th>";
  out += "</tr>\n";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    out += "<tr>";
    for (const auto& [key, label] : columns) {
      std::string v = at.contains(key) && at[key] < rows[r].size() ? rows[r][at[key]] : "";
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (!v.empty() && end != nullptr && *end == '\0' && key != "name") {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4g", x);
        v = buf;
      }
      out += "<td>" + html(v) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

const std::vector<std::pair<std::string, std::string>> kTable2 = {
    {"name", "creature"},
    {"mass_kg", "mass (kg)"},
    {"wing_area_m2", "wing area (m²)"},
    {"half_span_m", "half span (m)"},
    {"wing_loading_g_cm2", "wing loading (g/cm²)"},
    {"aspect_ratio", "aspect ratio"},
    {"frequency_hz", "wingbeat (Hz)"},
    {"average_speed_m_s", "mean speed (m/s)"},
    {"v_mp_m_s", "V_mp (m/s)"}};
const std::vector<std::pair<std::string, std::string>> kTable3 = {
    {"name", "creature"},
    {"strouhal_frequency_hz", "f (Hz)"},
    {"strouhal_amplitude_m", "amplitude A (m)"},
    {"strouhal_speed_m_s", "U (m/s)"},
    {"strouhal_number", "St = fA/U"},
    {"flight_time_s", "flight (s)"},
    {"end_reason", "ended"},
    {"fitness", "fitness"}};

// The power curve P = A/V + C V^3 (model/power_curve.h) made nondimensional by its minimum:
// with u = V / V_mp, P / P_mp = 3 / (4u) + u^3 / 4 (its minimum 1 at u = 1), as an inline SVG
// with the creature's mean speed marked.
std::string power_curve_svg(double speed_ratio) {
  const double w = 360, h = 220, x0 = 40, y0 = 190, sx = 140, sy = 60;
  auto p = [](double u) { return 0.75 / u + 0.25 * u * u * u; };
  std::string path;
  for (int i = 0; i <= 100; ++i) {
    const double v = 0.3 + 1.9 * i / 100.0;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s%.1f,%.1f", i ? " L" : "M", x0 + sx * v,
                  y0 - sy * std::min(p(v), 3.0));
    path += buf;
  }
  const double v = std::clamp(speed_ratio, 0.3, 2.2);
  const double mx = x0 + sx * v, my = y0 - sy * std::min(p(v), 3.0);
  char head[512], tail[512];
  std::snprintf(head, sizeof head,
                "<svg class=\"chart\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                "role=\"img\" aria-label=\"power curve\">"
                "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"#888\"/>"
                "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"10\" stroke=\"#888\"/>",
                w, h, w, h, x0, y0, w - 10, y0, x0, y0, x0);
  std::snprintf(tail, sizeof tail,
                "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"#036\"/>"
                "<text x=\"%.0f\" y=\"212\" font-size=\"11\">V / V_mp (1 at the minimum-power "
                "speed)</text><text x=\"4\" y=\"14\" font-size=\"11\">P / P_mp</text>"
                "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">mean speed %.2f V_mp</text></svg>",
                mx, my, x0 + 60, mx + 8, my - 8, speed_ratio);
  return std::string(head) + "<path d=\"" + path +
         "\" fill=\"none\" stroke=\"#c60\" stroke-width=\"2\"/>" + tail;
}

// The verdict of the convergence test (SPEC section 7) as batch-render wrote it.
std::string convergence_html(const std::filesystem::path& path) {
  const Json j = parse_json(read_file(path), path.string());
  const int n = j.value("substeps", 1);
  std::string out = std::string("<p class=\"") +
                    (j.value("converged", false) ? "converged\"><b>Converged</b>"
                                                 : "diverged\"><b>Not converged</b>") +
                    ": flown for up to " + short_number(j.value("seconds", 45.0)) + " s at " +
                    std::to_string(n) + " physics sub-steps a step and at " +
                    std::to_string(2 * n) + ", its flights" +
                    (j.value("converged", false) ? "" : " do not") +
                    " agree within the tolerances of SPEC section 7.</p>\n";
  if (const auto d = j.find("differences"); d != j.end() && !d->empty()) {
    out += "<ul>\n";
    for (const auto& x : *d) out += "<li>" + html(x.get<std::string>()) + "</li>\n";
    out += "</ul>\n";
  }
  return out;
}

// The disturbance experiments batch-render ran (SPEC section 11), one row each.
std::string disturbance_html(const std::filesystem::path& path) {
  const Json j = parse_json(read_file(path), path.string());
  std::string out =
      "<table>\n<tr><th>impulse</th><th>peak deviation (deg)</th><th>back within 10% (s)</th>"
      "<th>altitude lost (m)</th><th>crashed</th><th>path</th></tr>\n";
  auto cell = [](const Json& m, const char* key) -> std::string {
    const auto v = m.find(key);
    if (v == m.end()) return "";
    if (v->is_null()) return "never";
    if (v->is_number()) return short_number(v->get<double>());
    if (v->is_boolean()) return v->get<bool>() ? "yes" : "no";
    return v->is_string() ? v->get<std::string>() : v->dump();
  };
  for (const auto& [name, m] : j.items()) {
    std::string label = name;
    std::replace(label.begin(), label.end(), '_', ' ');
    if (m.contains("torque_n_m")) {
      const std::string steps = cell(m, "steps");
      label +=
          ", " + cell(m, "torque_n_m") + " N m for " + steps + (steps == "1" ? " step" : " steps");
    }
    out += "<tr><td>" + html(label) + "</td>";
    if (m.contains("none")) {
      out += "<td colspan=\"5\">none: " + html(m["none"].get<std::string>()) + "</td></tr>\n";
      continue;
    }
    for (const char* key :
         {"peak_deviation_deg", "return_within_10pct_s", "altitude_lost_m", "crashed", "path"}) {
      out += "<td>" + html(cell(m, key)) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::filesystem::path three_dir() {
  if (const char* p = std::getenv("FLYER_THREE_DIR"); p != nullptr && *p) return p;
  return "/usr/share/javascript/three";
}

std::string asset_text(const std::string& name) {
  return read_file(asset_dir() / "report" / name);
}

}  // namespace

ReportResult make_report(const ReportRequest& req) {
  auto say = [&](const std::string& line) {
    if (req.progress) req.progress(line);
  };
  if (req.runs.empty()) throw InputError("--runs: give at least one run directory");
  // Nothing is made before every input is known good.
  std::vector<EvolutionState> states;
  for (const auto& dir : req.runs) {
    if (inside(req.out, dir)) {
      throw InputError("--out: " + req.out.string() + " is inside the run " + dir.string() +
                       " (the report would be part of its own input)");
    }
    states.push_back(read_checkpoint(dir));
  }
  require_figure_python();
  const auto three = three_dir();
  for (const char* f : {"three.min.js", "examples/js/controls/OrbitControls.js"}) {
    if (!std::filesystem::exists(three / f)) {
      throw InputError((three / f).string() +
                       " is missing (install Debian's libjs-three, or set FLYER_THREE_DIR)");
    }
  }
  ReportResult result;
  std::error_code ec;
  std::filesystem::create_directories(req.out / "media", ec);
  std::filesystem::create_directories(req.out / "three", ec);
  if (ec) throw InputError("--out: cannot create " + req.out.string() + ": " + ec.message());

  write_if_changed(req.out / "three" / "three.min.js", read_file(three / "three.min.js"), result);
  write_if_changed(req.out / "three" / "OrbitControls.js",
                   read_file(three / "examples/js/controls/OrbitControls.js"), result);
  write_if_changed(req.out / "viewer.js", asset_text("viewer.js"), result);
  write_if_changed(req.out / "report.css", asset_text("report.css"), result);

  say("rendering the creatures (movies, stills, strips, viewer data)");
  BatchRequest b;
  b.runs = req.runs;
  b.top = req.top;
  b.out = req.out / "media";
  b.jobs = req.jobs;
  b.render.seconds = req.seconds;
  b.render.playback = 0.0;  // per creature, slow enough to show its wingbeat
  b.report_data = true;
  const BatchResult batch =
      batch_render(b, [&](const std::string& line) { say("media: " + line); });
  result.creatures = batch.rows.size();
  result.rendered = batch.rendered;
  result.up_to_date = batch.up_to_date;

  std::string index_body =
      "<table>\n<tr><th>run</th><th>species</th><th>generations</th>"
      "<th>population</th><th>best fitness</th><th>creatures</th></tr>\n";
  for (std::size_t i = 0; i < req.runs.size(); ++i) {
    const EvolutionState& s = states[i];
    std::vector<const IndexRow*> rows;
    for (const IndexRow& r : batch.rows) {
      if (r.run == req.runs[i].string()) rows.push_back(&r);
    }
    // The run's name as batch-render gave its creatures (their id less "-NAME").
    std::string base = "run" + std::to_string(i + 1);
    if (!rows.empty()) base = rows[0]->id.substr(0, rows[0]->id.size() - rows[0]->name.size() - 1);
    const std::string run_page = "run-" + base + ".html";

    // Figs. 14 and 15 for this run, drawn again only when its statistics changed.
    const auto charts = req.out / "charts" / base;
    std::filesystem::create_directories(charts / "data", ec);
    std::string csv = stats_csv_header();
    for (const GenerationStats& g : s.stats) csv += stats_csv_row(g);
    const bool stats_changed = write_if_changed(
        charts / "data" / ("stats_1_" + s.config.species.name + ".csv"), csv, result);
    if (stats_changed || !std::filesystem::exists(charts / "fig14_fitness.png") ||
        !std::filesystem::exists(charts / "fig15_errors.png")) {
      say(base + ": drawing its fitness charts (tools/figures.py)");
      draw_figure_charts(charts, "fig14,fig15");
    }

    // Settings: config.json key by key, nested objects flattened (run.eval.fitness.k1, ...),
    // long texts (the species file it embeds) cut short.
    std::string settings = "<table class=\"settings\">\n";
    std::function<void(const std::string&, const Json&)> add = [&](const std::string& key,
                                                                   const Json& v) {
      if (v.is_object()) {
        for (const auto& [k, x] : v.items()) add(key.empty() ? k : key + "." + k, x);
        return;
      }
      std::string text = v.is_string() ? v.get<std::string>() : v.dump();
      if (text.size() > 160)
        text = text.substr(0, 120) + " ... (" + std::to_string(text.size()) + " characters)";
      settings += "<tr><th>" + html(key) + "</th><td>" + html(text) + "</td></tr>\n";
    };
    try {
      add("", parse_json(read_file(req.runs[i] / "config.json"), "config.json"));
    } catch (const std::exception&) {
      settings += "<tr><td>no readable config.json</td></tr>\n";
    }
    settings += "</table>\n";

    std::vector<std::vector<std::string>> table_rows;
    std::string creatures = "<ul class=\"creatures\">\n";
    for (const IndexRow* r : rows) {
      const auto parsed =
          parse_csv(read_file(req.out / "media" / (r->id + ".row.csv")), r->id + ".row.csv");
      if (table_rows.empty() && !parsed.empty()) table_rows.push_back(parsed[0].fields);
      std::vector<std::string> values;
      if (parsed.size() > 1) values = parsed[1].fields;
      if (!values.empty()) table_rows.push_back(values);
      const std::string creature_page = "creature-" + r->id + ".html";
      creatures += "<li><a href=\"" + html(creature_page) + "\"><img src=\"media/" +
                   html(r->still) + "\" alt=\"" + html(r->name) + "\" width=\"240\"><br>" +
                   html(r->name) + "</a> fitness " + short_number(r->fitness) + "</li>\n";

      // The creature's page.
      std::vector<std::vector<std::string>> one = {table_rows[0]};
      if (!values.empty()) one.push_back(values);
      std::string body = "<p><a href=\"" + html(run_page) + "\">" + html(base) + "</a>, " +
                         html(r->species) + ", fitness " + short_number(r->fitness) + "</p>\n";
      body += "<h2>Flight in 3D</h2>\n<div class=\"viewer\" data-flight=\"" + html(r->id) +
              "\"></div>\n";
      body += "<h2>Movie</h2>\n<video src=\"media/" + html(r->movie) +
              "\" controls muted preload=\"metadata\" width=\"640\"></video>\n<p>playback " +
              format_number(r->playback) + " (" + (r->playback < 1 ? "slow motion" : "real time") +
              ")</p>\n";
      body += "<h2>Still and film strip</h2>\n<img src=\"media/" + html(r->still) +
              "\" alt=\"still\" width=\"640\"><br>\n<img src=\"media/" + html(r->strip) +
              "\" alt=\"film strip\" class=\"strip\">\n";
      body += "<h2>Convergence</h2>\n" +
              convergence_html(req.out / "media" / (r->id + ".converge.json"));
      body += "<h2>Disturbances</h2>\n" +
              disturbance_html(req.out / "media" / (r->id + ".disturb.json"));
      body += "<h2>Table 2</h2>\n" + table(one, kTable2);
      body += "<h2>Strouhal number and flight (Table 3)</h2>\n" + table(one, kTable3);
      body += "<h2>Power curve</h2>\n" +
              power_curve_svg(r->v_mp_m_s > 0 ? r->average_speed_m_s / r->v_mp_m_s : 0.0) +
              "\n<p>Mean speed " + short_number(r->average_speed_m_s) + " m/s, V_mp " +
              short_number(r->v_mp_m_s) + " m/s.</p>\n";
      write_if_changed(req.out / creature_page,
                       page(r->name + " (" + base + ")", body,
                            "<script src=\"three/three.min.js\"></script>\n"
                            "<script src=\"three/OrbitControls.js\"></script>\n"
                            "<script src=\"media/" +
                                html(r->id) +
                                ".flight.js\"></script>\n"
                                "<script src=\"viewer.js\"></script>\n"),
                       result);
    }
    creatures += "</ul>\n";
    std::string body = "<h2>Settings</h2>\n" + settings;
    body += "<h2>Fitness and sub-scores by generation</h2>\n<img src=\"charts/" + html(base) +
            "/fig14_fitness.png\" alt=\"fitness by generation\" class=\"wide\"><br>\n<img "
            "src=\"charts/" +
            html(base) + "/fig15_errors.png\" alt=\"morphological errors and clapping\">\n";
    body += "<h2>Its best creatures</h2>\n" + creatures;
    body += "<h2>Table 2</h2>\n" + table(table_rows, kTable2);
    body += "<h2>Table 3</h2>\n" + table(table_rows, kTable3);
    write_if_changed(req.out / run_page, page(base, body), result);
    index_body += "<tr><td><a href=\"" + html(run_page) + "\">" + html(base) + "</a></td><td>" +
                  html(s.config.species.name) + "</td><td>" + std::to_string(s.generation + 1) +
                  "</td><td>" + std::to_string(s.cells.size()) + "</td><td>" +
                  (s.stats.empty() ? std::string("") : short_number(s.stats.back().best_fitness)) +
                  "</td><td>" + std::to_string(rows.size()) + "</td></tr>\n";
  }
  index_body += "</table>\n";
  write_if_changed(req.out / "index.html", page("flyer report", index_body), result);
  result.index = req.out / "index.html";
  return result;
}

}  // namespace flyer
