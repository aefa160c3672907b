// build_report: the page of one plan (report.hpp).
#include "hump/report/report.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hump/io/result_json.hpp"
#include "hump/report/reach_shape.hpp"
#include "hump/report/viewer_page.hpp"
#include "report_internal.hpp"

namespace hump {

namespace detail {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

const char* report_css() {
  return "body{font-family:sans-serif;max-width:1000px;margin:1em auto;padding:0 1em;color:#222}"
         "h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}"
         "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em "
         ".5em;text-align:right}th{background:#f3f3f3}td.l,th.l{text-align:left}"
         "figure{margin:1em 0}figcaption{font-size:.9em;color:#444;max-width:760px}"
         ".fail{color:#b03a2e;font-weight:bold}.ok{color:#1e7d32}.meta{color:#555}"
         "code{background:#f5f5f5;padding:0 .2em}";
}

}  // namespace detail

namespace {

using detail::fixed;

// The scenario file's first comment line: its one-line description.
std::string scenario_description(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (in && std::getline(in, line) && line.rfind('#', 0) == 0) {
    line.erase(0, line.find_first_not_of("# "));
    return line;
  }
  return {};
}

std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return s;
}

void figure_html(std::ostringstream& h, const ReportFigure& f) {
  h << "<figure><img src=\"" << xml_escape(f.file) << "\" alt=\"" << xml_escape(f.plot.title)
    << "\"><figcaption>" << xml_escape(f.caption) << "</figcaption></figure>\n";
}

// The measures table of one movement: ours without its retreat, ours over all phases, the paper.
void measures_table(std::ostringstream& h, const MovementResult& m, const PaperMovement* paper,
                    const ReachShape& reach, bool wall_clock) {
  const Measures& a = m.measures;
  const Measures& b = m.measures_all_phases;
  h << "<table><tr><th class=\"l\">measure</th><th>ours: without its retreat (the paper's "
       "convention)</th><th>ours: all phases</th><th>paper</th></tr>\n";
  auto row = [&](const std::string& name, const std::string& x, const std::string& y,
                 const std::string& p) {
    h << "<tr><td class=\"l\">" << name << "</td><td>" << x << "</td><td>" << y << "</td><td>" << p
      << "</td></tr>\n";
  };
  row("NJS, L = path length", fixed(a.njs, 1), fixed(b.njs, 1), "—");
  row("NJS, L = start–goal distance", fixed(a.njs_chord, 1), fixed(b.njs_chord, 1),
      paper ? fixed(paper->njs, 2) + "¹" : "—");
  row("NMU (10 % rule)", std::to_string(a.nmu), std::to_string(b.nmu),
      paper ? std::to_string(paper->nmu) +
                  (paper->note.empty() ? "" : " (" + xml_escape(paper->note) + ")")
            : "—");
  row("LDLJ", fixed(a.ldlj, 2), fixed(b.ldlj, 2), "—");
  row("SPARC", fixed(a.sparc, 2), fixed(b.sparc, 2), "—");
  row("duration (s)", fixed(a.duration, 2), fixed(b.duration, 2), "—");
  row("path length (m)", fixed(a.path_length, 3), fixed(b.path_length, 3), "—");
  row("peak speed (m/s)", fixed(a.peak_speed, 4), fixed(b.peak_speed, 4), "—");
  // The reach's shape (report/reach_shape.hpp), over the movement without its retreat.
  row("time to peak speed / duration (minimum jerk 0.5)", fixed(reach.peak_time_fraction, 3), "",
      "—");
  row("peak / mean speed (minimum jerk 1.875)", fixed(reach.peak_to_mean, 3), "", "—");
  row("approach starts at (fraction of the duration)", fixed(reach.approach_start_fraction, 3),
      "", "—");
  row("hand widest open at (fraction; paper: about 2/3)",
      fixed(reach.largest_aperture_fraction, 3) +
          (std::isfinite(reach.largest_aperture)
               ? " (" + fixed(reach.largest_aperture * 1000.0, 1) + " mm)"
               : ""),
      "", "—");
  if (wall_clock)
    row("solve time (ms)", fixed(m.solve_ms, 0), "", paper ? fixed(paper->solve_ms, 0) + "²" : "—");
  h << "</table>\n";
}

void avoidance_table(std::ostringstream& h, const AvoidanceAnalysis& a) {
  h << "<table><tr><th class=\"l\">pick's retreat + place's transport and "
       "approach</th><th>ours</th></tr>\n";
  auto row = [&](const std::string& name, const std::string& v) {
    h << "<tr><td class=\"l\">" << name << "</td><td>" << v << "</td></tr>\n";
  };
  row("back-and-forth movement used (bounce posture)", a.bounce_used ? "yes" : "no");
  row("peak transport component |dx/dt| (m/s)", fixed(a.peak_transport_rate, 4));
  row("peak lift/descend component |dl/dt| over the transport (m/s)", fixed(a.peak_lift_rate, 4));
  row("largest distance from the start–goal line l over the transport (m)", fixed(a.max_lift, 3));
  row("NMU of the tangential speed (eq. 41)", std::to_string(a.tangential_nmu));
  row("NMU of the hand speed", std::to_string(a.measures.nmu));
  row("median |torsion| over the middle 80 % of the transport (1/m)",
      fixed(a.median_abs_torsion, 3));
  row("distance from the best-fit plane over that window, RMS / largest (mm)",
      fixed(a.plane_rms * 1000.0, 1) + " / " + fixed(a.plane_max * 1000.0, 1));
  row("flatness: plane RMS / spread of the path within its plane (spread, mm)",
      fixed(a.plane_flatness, 3) + " (" + fixed(a.plane_spread * 1000.0, 1) + ")");
  row("torsion weighted by |v × a|² over that window (1/m)", fixed(a.weighted_torsion, 3));
  row("two-thirds power law v = K·κ^β over that window: β (law: −1/3) / R²",
      fixed(a.power_law_exponent, 3) + " / " + fixed(a.power_law_r_squared, 3));
  row("NJS, L = path length / start–goal distance",
      fixed(a.measures.njs, 1) + " / " + fixed(a.measures.njs_chord, 1));
  row("duration (s)", fixed(a.measures.duration, 2));
  h << "</table>\n";
}

}  // namespace

Report build_report(const Problem& problem, const Plan& plan, const ReportOptions& options) {
  Report r;
  const PaperExperiment* paper =
      options.paper ? options.paper : find_paper_experiment_for(problem.source);
  std::string title = options.title;
  if (title.empty()) title = scenario_description(problem.source);
  if (title.empty()) title = std::filesystem::path(problem.source).filename().string();
  const double rate = options.sample_rate_hz;
  // The viewer page goes into viewer/ when its bundle is built; without one the report is
  // still written, and says so where the links would be.
  const std::string bundle =
      options.viewer_bundle.empty() ? viewer_bundle_dir() : options.viewer_bundle;
  const bool viewer = viewer_bundle_present(bundle);

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"generator\" content=\"hump report\"><title>"
    << xml_escape(title) << "</title><style>" << detail::report_css() << "</style></head><body>\n";
  h << "<h1>" << xml_escape(title) << "</h1>\n";
  h << "<p class=\"meta\">Scenario <code>" << xml_escape(problem.source) << "</code> · "
    << (plan.ok() ? "<span class=\"ok\">every movement planned</span>"
                  : "<span class=\"fail\">some movement has no solution</span>");
  if (options.wall_clock)
    h << " · planned in " << fixed(plan.solve_ms, 0) << " ms on "
      << xml_escape(machine_description());
  h << " · result: <a href=\"result.json\">result.json</a>";
  if (viewer)
    h << " · <a href=\"viewer/index.html\">the whole task in the 3D viewer</a>; each movement "
         "below links to it at that movement</p>\n";
  else
    h << "</p>\n<p class=\"meta\">No 3D viewer in this report: the viewer bundle is not built "
         "(run <code>scripts/setup</code> or <code>scripts/viewer-build</code>, then write the "
         "report again, or run <code>hump view result.json -o DIR</code> later).</p>\n";
  if (paper) {
    h << "<p>Paper: " << xml_escape(paper->title);
    if (!paper->finding.empty()) h << ". It reports: " << xml_escape(paper->finding);
    h << "</p>\n";
  }

  // Summary of the movements.
  h << "<h2>Movements</h2>\n<table><tr><th class=\"l\">movement</th><th class=\"l\">type</th>"
       "<th class=\"l\">status</th><th class=\"l\">strategy³</th><th>duration (s)</th>"
       "<th>NJS (L = path)</th><th>NJS (L = "
       "distance) / paper¹</th><th>NMU / paper</th><th>held object's largest tilt</th>"
    << (options.wall_clock ? "<th>solve ms / paper²</th>" : "") << "</tr>\n";
  for (const MovementResult& m : plan.movements) {
    const PaperMovement* pm = paper ? find_paper_movement(*paper, m.name) : nullptr;
    h << "<tr><td class=\"l\"><a href=\"#m-" << file_stem(m.name) << "\">" << xml_escape(m.name)
      << "</a></td><td class=\"l\">" << to_string(m.type) << "</td><td class=\"l\">"
      << (m.ok() ? "<span class=\"ok\">ok</span>" : "<span class=\"fail\">failed</span>") << "</td>"
      << "<td class=\"l\">" << (m.ok() ? xml_escape(m.strategy) : "—") << "</td>";
    if (m.ok())
      h << "<td>" << fixed(m.measures_all_phases.duration, 2) << "</td><td>"
        << fixed(m.measures.njs, 1) << "</td><td>" << fixed(m.measures.njs_chord, 1) << " / "
        << (pm ? fixed(pm->njs, 2) : "—") << "</td><td>" << m.measures.nmu << " / "
        << (pm ? std::to_string(pm->nmu) : "—") << "</td>";
    else
      h << "<td>—</td><td>—</td><td>— / " << (pm ? fixed(pm->njs, 2) : "—") << "</td><td>— / "
        << (pm ? std::to_string(pm->nmu) : "—") << "</td>";
    // The upright cone of a carried object (keep_upright): how far it tilted, of how much.
    constexpr double kDeg = 180.0 / std::numbers::pi;
    if (m.ok() && m.tilt)
      h << "<td>" << xml_escape(m.tilt->object) << " " << fixed(m.tilt->largest * kDeg, 2)
        << "° (at most " << fixed(m.tilt->allowed * kDeg, 1) << "°)</td>";
    else
      h << "<td>—</td>";
    if (options.wall_clock)
      h << "<td>" << fixed(m.solve_ms, 0) << " / " << (pm ? fixed(pm->solve_ms, 0) : "—")
        << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";

  // The whole task.
  const std::vector<PhaseRef> every = all_phases(plan);
  if (!every.empty()) {
    const HandSamples s = sample_hand(problem.robot, plan, every, rate);
    h << "<h2>Whole task</h2>\n";
    const std::string what =
        "Shaded bands: phases (T transport, A approach, R retreat), movements "
        "named above them; red triangles: the arm at rest.";
    r.figures.push_back({"task_position.svg", "Hand (palm) position over the whole task. " + what,
                         detail::position_plot(s, "Hand position, whole task", 0.0, true)});
    r.figures.push_back({"task_speed.svg", "Hand (palm) speed over the whole task. " + what,
                         detail::speed_plot(s, "Hand speed, whole task", 0.0, true)});
    figure_html(h, r.figures[r.figures.size() - 2]);
    figure_html(h, r.figures.back());
  }

  // Each movement.
  for (int i = 0; i < static_cast<int>(plan.movements.size()); ++i) {
    const MovementResult& m = plan.movements[static_cast<std::size_t>(i)];
    const PaperMovement* pm = paper ? find_paper_movement(*paper, m.name) : nullptr;
    h << "<h2 id=\"m-" << file_stem(m.name) << "\">Movement " << i + 1 << ": " << xml_escape(m.name)
      << " (" << to_string(m.type) << ")" << (pm ? " — paper " + xml_escape(pm->figure) : "")
      << "</h2>\n";
    // Movement i of the result document: the viewer's 0-based #movement index.
    if (viewer && !m.phases.empty())
      h << "<p><a class=\"viewer\" href=\"viewer/index.html#movement=" << i << "\">"
        << (m.ok() ? "Open this movement in the 3D viewer"
                 : "Open the phases planned before the failure in the 3D viewer")
        << "</a></p>\n";
    if (!m.ok()) {
      h << "<p class=\"fail\">No solution: " << xml_escape(failure_text(m)) << "</p>\n";
      continue;
    }
    if (!m.phases.empty()) {
      const HandSamples s = sample_hand(problem.robot, plan, movement_phases(plan, i), rate);
      std::string stem = std::to_string(i + 1);  // "m1_pick" (appended: see report_write.cpp)
      stem.insert(0, 1, 'm');
      stem += '_';
      stem += file_stem(m.name);
      const double t0 = s.t[0];
      std::string phases;
      for (const PhaseResult& ph : m.phases)
        phases += (phases.empty() ? "" : ", ") + ph.name +
                  (ph.bounce_used ? " (with a bounce posture)" : "") +
                  (ph.trajectory.kind() == PhaseKind::kVia
                       ? " (through " + std::to_string(ph.trajectory.via_times().size()) +
                             " via-postures)"
                       : "");
      r.figures.push_back({stem + "_position.svg",
                           "Hand position during " + m.name + ": " + phases + ".",
                           detail::position_plot(s, "Hand position, " + m.name, t0, false)});
      r.figures.push_back({stem + "_speed.svg",
                           "Hand speed during " + m.name + ". Red triangles: the arm at rest.",
                           detail::speed_plot(s, "Hand speed, " + m.name, t0, false)});
      figure_html(h, r.figures[r.figures.size() - 2]);
      figure_html(h, r.figures.back());
    }
    const ReachShape reach = movement_phases(plan, i, true).empty()
                                 ? ReachShape{}
                                 : reach_shape(problem.robot, plan, i, rate);
    measures_table(h, m, pm, reach, options.wall_clock);
  }

  // Obstacle avoidance: every planned pick (with a retreat) followed by a planned place.
  for (int i = 0; i + 1 < static_cast<int>(plan.movements.size()); ++i) {
    if (avoidance_segment(plan, i).empty()) continue;
    const detail::AvoidanceData d = detail::avoidance_data(problem.robot, plan, i, rate);
    const std::string name = d.analysis.pick + " → " + d.analysis.place;
    const std::string stem =
        "avoid_" + file_stem(d.analysis.pick) + "_" + file_stem(d.analysis.place);
    h << "<h2>Obstacle avoidance: " << xml_escape(name)
      << "</h2>\n<p>The stretch the paper "
         "analyses: the pick's retreat and the place's transport and approach. Transport "
         "component: along the straight line from the start to the end of the stretch; "
         "lift/descend component: the distance l from that line (eq. 40); tangential speed "
         "(eq. 41).</p>\n";
    r.figures.push_back({stem + "_components.svg",
                         "Hand speed components over " + name + " (paper Figures 25, 29–31 (a)).",
                         detail::components_plot(d, "Speed components, " + name)});
    r.figures.push_back({stem + "_torsion.svg",
                         "Hand torsion (eq. 39) over " + name +
                             " (paper Figures 25, 29–31 (b)). "
                             "It is undefined (gaps) where the path is straight and unstable where "
                             "speed or acceleration vanish (ends, stops); the range is clipped.",
                         detail::torsion_plot(d, "Hand torsion, " + name)});
    figure_html(h, r.figures[r.figures.size() - 2]);
    figure_html(h, r.figures.back());
    avoidance_table(h, d.analysis);
    r.avoidance.push_back(d.analysis);
  }

  h << "<h2>Conventions</h2>\n<ul>"
       "<li>The hand is the palm point of ARoS's arm; its path is sampled at "
    << fixed(rate, 0)
    << " Hz from the closed-form phases (positions by forward kinematics, "
       "velocities exact by the palm Jacobian), not from the planner's coarse samples.</li>"
       "<li>A movement's measures leave its retreat to the next movement (the paper's "
       "convention); the \"all phases\" column includes it. NJS is given with L = path "
       "length and with L = straight start–goal distance (docs/metrics.md).</li>"
       "<li>¹ The paper's NJS; the original planner used the straight start–goal distance "
       "for L (docs/metrics.md). ² The paper's solve times were measured on an "
       "Intel i7-4770 at 3.4 GHz, with an external modelling program called for every NLP.</li>"
       "<li>³ How the transport was made: <code>direct</code> (22), <code>bounce</code> (a "
       "bounce posture, (23)) or <code>via(k)</code>, the minimum-jerk movement through k "
       "via-postures when no bounce posture clears (docs/via-postures.md).</li>"
       "<li>NMU: the paper's rule, a rise between adjacent speed extrema larger than 10 % of "
       "the peak speed counts one unit. LDLJ and SPARC: docs/metrics.md.</li></ul>\n";
  h << "</body></html>\n";
  r.html = h.str();
  ResultOptions ro;
  ro.wall_clock = options.wall_clock;
  r.result_json = result_to_json(problem, plan, ro);
  if (viewer)
    for (auto& [name, content] : viewer_page_files(r.result_json, "result.json", bundle))
      r.viewer_files.emplace_back("viewer/" + name, std::move(content));
  return r;
}

}  // namespace hump
