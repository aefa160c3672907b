// Writing report folders (all files or none) and the experiments index page (report.hpp).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "hump/report/report.hpp"
#include "report_internal.hpp"

namespace hump {

namespace fs = std::filesystem;

namespace {

constexpr const char* kGeneratorMeta = "<meta name=\"generator\" content=\"hump report\">";

// A folder may be replaced when it is empty or holds a report written by hump: never a
// folder of the user's that happens to be named.
bool replaceable(const fs::path& dir) {
  if (fs::is_empty(dir)) return true;
  std::ifstream in(dir / "index.html");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find(kGeneratorMeta) != std::string::npos;
}

// A hidden sibling of `target` for the folder being written or the old one moved aside:
// ".NAME.TAG-PID-N". (Built by appending: GCC 12 warns falsely on "." + std::string&&.)
fs::path sibling(const fs::path& parent, const fs::path& target, const char* tag) {
  static std::atomic<int> counter{0};
  std::string name(".");
  name += target.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter++);
  return parent / name;
}

}  // namespace

void write_folder_atomically(const std::string& dir,
                             const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path target = fs::path(dir).lexically_normal();
  if (target.empty() || target.filename().empty() || target.filename() == "." ||
      target.filename() == "..")
    throw std::runtime_error("cannot write the report folder \"" + dir + "\": name a folder");
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());
  if (fs::exists(target)) {
    if (!fs::is_directory(target))
      throw std::runtime_error("cannot write the report folder " + target.string() +
                               ": a file of that name exists");
    if (!replaceable(target))
      throw std::runtime_error("not replacing " + target.string() +
                               ": it exists and does not hold a hump report (no index.html "
                               "written by hump); name a new or empty folder");
  }
  const fs::path tmp = sibling(parent, target, ".tmp-");
  fs::create_directory(tmp, ec);
  if (ec) throw std::runtime_error("cannot create " + tmp.string() + ": " + ec.message());
  try {
    for (const auto& [name, content] : files) {
      const fs::path rel(name);
      const bool escapes = rel.empty() || rel.is_absolute() ||
                           std::any_of(rel.begin(), rel.end(), [](const fs::path& c) { return c == ".."; });
      if (escapes) throw std::runtime_error("report file \"" + name + "\" leaves the report folder");
      const fs::path p = tmp / rel;
      fs::create_directories(p.parent_path());
      std::ofstream out(p, std::ios::binary);
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
      out.close();
      if (!out) throw std::runtime_error("cannot write " + p.string());
    }
    // Swap the finished folder in; an old report is moved aside first and removed after.
    const fs::path old = sibling(parent, target, ".old-");
    const bool had_old = fs::exists(target);
    if (had_old) fs::rename(target, old);
    fs::rename(tmp, target, ec);
    if (ec) {
      if (had_old) fs::rename(old, target);
      throw std::runtime_error("cannot move the report into " + target.string() + ": " +
                               ec.message());
    }
    if (had_old) fs::remove_all(old, ec);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

void write_report(const std::string& dir, const Report& report) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("index.html", report.html);
  for (const ReportFigure& f : report.figures) files.emplace_back(f.file, render_svg(f.plot));
  if (!report.result_json.empty()) files.emplace_back("result.json", report.result_json);
  files.insert(files.end(), report.viewer_files.begin(), report.viewer_files.end());
  write_folder_atomically(dir, files);
}

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int cores = 0;
  while (std::getline(in, line)) {
    if (line.rfind("processor", 0) == 0) ++cores;
    if (model.empty() && line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  if (model.empty()) return "unknown machine";
  return model + " (" + std::to_string(cores) + (cores == 1 ? " core)" : " cores)");
}

ExperimentSummary summarize(const PaperExperiment& experiment, const std::string& folder,
                            const Plan& plan, const Report& report) {
  ExperimentSummary s;
  s.experiment = &experiment;
  s.folder = folder;
  s.planned = plan.ok() && plan.movements.size() > 0;
  s.viewer = !report.viewer_files.empty();
  s.solve_ms = plan.solve_ms;
  for (const MovementResult& m : plan.movements) {
    MovementSummary ms{m.name, m.type, m.ok(), {}, m.measures, m.measures_all_phases, m.solve_ms};
    if (!m.ok()) ms.failure = failure_text(m);
    s.movements.push_back(std::move(ms));
  }
  if (!report.avoidance.empty()) s.avoidance = report.avoidance.front();
  return s;
}

namespace {

using detail::fixed;

void results_table(std::ostringstream& h, const ExperimentSummary& row, bool wall_clock) {
  const PaperExperiment& e = *row.experiment;
  h << "<h3><a href=\"" << xml_escape(row.folder) << "/index.html\">" << xml_escape(e.title)
    << "</a></h3>\n<table><tr><th class=\"l\">movement</th><th class=\"l\">status</th>"
       "<th>NJS (L = path)</th><th>NJS (L = distance)</th><th>paper NJS¹</th><th>NMU</th>"
       "<th>paper NMU</th>"
    << (wall_clock ? "<th>solve ms</th><th>paper ms²</th>" : "") << "</tr>\n";
  for (std::size_t i = 0; i < row.movements.size(); ++i) {
    const MovementSummary& m = row.movements[i];
    const PaperMovement* p = find_paper_movement(e, m.name);
    h << "<tr><td class=\"l\">" << xml_escape(m.name) << " (" << to_string(m.type) << ")";
    // The movement in the report's viewer page (0-based index into the result's movements).
    if (row.viewer && m.ok)
      h << " · <a href=\"" << xml_escape(row.folder) << "/viewer/index.html#movement=" << i
        << "\">3D</a>";
    h << "</td>";
    if (m.ok)
      h << "<td class=\"l ok\">ok</td><td>" << fixed(m.measures.njs, 1) << "</td><td>"
        << fixed(m.measures.njs_chord, 1) << "</td>";
    else
      h << "<td class=\"l fail\">" << xml_escape(m.failure) << "</td><td>—</td><td>—</td>";
    h << "<td>" << (p ? fixed(p->njs, 2) : "—") << "</td><td>"
      << (m.ok ? std::to_string(m.measures.nmu) : "—") << "</td><td>"
      << (p ? std::to_string(p->nmu) : "—") << "</td>";
    if (wall_clock)
      h << "<td>" << fixed(m.solve_ms, 0) << "</td><td>" << (p ? fixed(p->solve_ms, 0) : "—")
        << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
}

void obstacle_row(std::ostringstream& h, const ExperimentSummary& row, bool wall_clock) {
  const PaperExperiment& e = *row.experiment;
  h << "<tr><td class=\"l\"><a href=\"" << xml_escape(row.folder) << "/index.html\">"
    << xml_escape(e.name) << "</a></td><td class=\"l\">" << (e.expect_plan ? "on" : "off")
    << "</td>";
  std::string outcome = "planned";
  for (const MovementSummary& m : row.movements)
    if (!m.ok) outcome = m.name + " failed in " + m.failure;
  h << "<td class=\"l " << (row.planned ? "ok" : "fail") << "\">" << xml_escape(outcome) << "</td>";
  if (row.avoidance) {
    const AvoidanceAnalysis& a = *row.avoidance;
    h << "<td>" << (a.bounce_used ? "yes" : "no") << "</td><td>"
      << fixed(a.peak_lift_rate * 1000.0, 1) << "</td><td>" << fixed(a.max_lift * 1000.0, 0)
      << "</td><td>" << a.tangential_nmu << "</td><td>" << a.measures.nmu << "</td><td>"
      << fixed(a.median_abs_torsion, 3) << "</td><td>" << fixed(a.plane_rms * 1000.0, 1) << "</td>";
  } else {
    h << "<td>—</td><td>—</td><td>—</td><td>—</td><td>—</td><td>—</td><td>—</td>";
  }
  if (wall_clock) h << "<td>" << fixed(row.solve_ms, 0) << "</td>";
  h << "<td class=\"l\">"
    << xml_escape(e.finding.empty() ? "not reported" : e.figures + ": " + e.finding)
    << "</td></tr>\n";
}

}  // namespace

std::string experiments_index_html(const std::vector<ExperimentSummary>& rows, bool wall_clock,
                                   const std::optional<BenchmarksSection>& benchmarks) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"generator\" content=\"hump experiments\"><title>HUMP: the paper's "
       "experiments</title><style>"
    << detail::report_css() << "</style></head><body>\n<h1>The paper's experiments, rerun</h1>\n";
  h << "<p class=\"meta\">Each experiment of the paper (Gulletta et al., \"A Human-like "
       "Upper-limb Motion Planner: Generating naturalistic movements for humanoid robots\", "
       "International Journal of Advanced Robotic Systems, 2021; sections \"Results\", "
       "\"Naturalistic obstacles-avoidance\") planned from its scenario file; each link opens its report with "
       "the figures"
    << (std::any_of(rows.begin(), rows.end(), [](const ExperimentSummary& r) { return r.viewer; })
            ? ", each <em>3D</em> link a movement in the report's 3D viewer."
            : ". (No 3D viewer: its bundle is not built; run scripts/setup.)")
    << (wall_clock ? " Solve times measured on " + xml_escape(machine_description()) + "." : "")
    << "</p>\n";
  bool results = false, obstacles = false;
  for (const ExperimentSummary& r : rows)
    (r.experiment->group == "obstacle_study" ? obstacles : results) = true;
  if (results) {
    h << "<h2>Results: obstacle-free move, toy vehicle, serving a drink</h2>\n";
    for (const ExperimentSummary& r : rows)
      if (r.experiment->group != "obstacle_study") results_table(h, r, wall_clock);
    h << "<p class=\"meta\">NMU and NJS of a movement leave its retreat to the next movement "
         "(the paper's convention). ¹ The original used the straight start–goal distance for L. "
         "² Intel i7-4770 at 3.4 GHz.</p>\n";
  }
  if (obstacles) {
    h << "<h2>Naturalistic obstacle avoidance (Table 11, Figures 24–31)</h2>\n<p>Analysed "
         "over the pick's retreat and the place's transport and approach; peak |dl/dt| and max l "
         "over the place's transport.</p>\n<table><tr>"
         "<th class=\"l\">configuration</th><th class=\"l\">avoidance</th><th class=\"l\">"
         "outcome</th><th>bounce</th><th>peak |dl/dt| (mm/s)</th><th>max l (mm)</th>"
         "<th>NMU tangential</th><th>NMU speed</th><th>median |torsion| (1/m)</th>"
         "<th>plane RMS (mm)</th>"
      << (wall_clock ? "<th>solve ms</th>" : "") << "<th class=\"l\">paper</th></tr>\n";
    for (const ExperimentSummary& r : rows)
      if (r.experiment->group == "obstacle_study") obstacle_row(h, r, wall_clock);
    h << "</table>\n";
  }
  if (benchmarks) {
    h << "<h2>Beside RRT, RRTConnect, RRT*, PRM and PRM* (Tables 1–9)</h2>\n<p>The same "
         "movements planned by the sampling-based planners of OMPL, in one run with HUMP: "
         "solve times, success, NJS and NMU, with the paper's tables beside, in "
         "<code>docs/benchmarks.md</code> of the hump repository (scripts/benchmarks "
         "regenerates it).</p>\n<p><img src=\""
      << xml_escape(benchmarks->figure)
      << "\" alt=\"Solve time of every trial per movement and planner, log scale\" "
         "style=\"max-width:100%\"></p>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace hump
