// The result reader. nlohmann::json gives the values but not where they are, so a small scanner
// walks the (already valid) text along the key path of an error to find its line and column.
#include "hump/io/result_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

#include "hump/io/input_error.hpp"
#include "hump/io/result_json.hpp"
#include "hump/plan/movement_strategy.hpp"

namespace hump {

namespace {

using Json = nlohmann::json;
using Step = std::variant<std::string, size_t>;  // object key or array index
using Path = std::vector<Step>;

// Offset of the value at `path` in valid JSON text, or of the deepest container on the way
// when the path leaves the document (a missing key points at its object).
class Locator {
 public:
  explicit Locator(const std::string& text) : s_(text) {}

  size_t find(const Path& path) {
    i_ = s_.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte order mark
    ws();
    size_t found = i_;
    for (const Step& step : path) {
      ws();
      if (const auto* key = std::get_if<std::string>(&step)) {
        if (peek() != '{') return found;
        ++i_;
        bool hit = false;
        for (;;) {
          ws();
          if (peek() != '"') break;
          const size_t k0 = i_ + 1;
          skip_string();
          const std::string k = s_.substr(k0, i_ - 1 - k0);
          ws();
          if (peek() == ':') ++i_;
          ws();
          if (k == *key) {
            hit = true;
            break;
          }
          skip_value();
          ws();
          if (peek() == ',') ++i_;
        }
        if (!hit) return found;
      } else {
        const size_t index = std::get<size_t>(step);
        if (peek() != '[') return found;
        ++i_;
        for (size_t k = 0; k < index; ++k) {
          ws();
          if (peek() == ']' || peek() == '\0') return found;
          skip_value();
          ws();
          if (peek() == ',') ++i_;
        }
        ws();
        if (peek() == ']') return found;
      }
      found = i_;
    }
    return found;
  }

 private:
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void ws() {
    while (i_ < s_.size() && std::strchr(" \t\r\n", s_[i_]) && s_[i_] != '\0') ++i_;
  }
  void skip_string() {
    ++i_;
    while (i_ < s_.size() && s_[i_] != '"') i_ += s_[i_] == '\\' ? 2 : 1;
    ++i_;
  }
  void skip_value() {
    ws();
    const char c = peek();
    if (c == '"') return skip_string();
    if (c == '{' || c == '[') {
      int depth = 0;
      while (i_ < s_.size()) {
        const char d = s_[i_];
        if (d == '"') {
          skip_string();
          continue;
        }
        if (d == '{' || d == '[') ++depth;
        if (d == '}' || d == ']') --depth;
        ++i_;
        if (depth == 0) return;
      }
      return;
    }
    while (i_ < s_.size() && !std::strchr(",}] \t\r\n", s_[i_])) ++i_;
  }

  const std::string& s_;
  size_t i_ = 0;
};

// 1-based line and column (in bytes) of an offset.
std::pair<int, int> line_column(const std::string& text, size_t offset) {
  int line = 1, column = 1;
  for (size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

std::string describe(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "the string \"" + s + "\"";
    }
    case Json::value_t::array: return "an array of " + std::to_string(j.size());
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    default: {
      std::ostringstream out;
      out.precision(17);
      out << j.get<double>();
      return "the number " + out.str();
    }
  }
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const {
    Locator locator(text_);
    const auto [line, column] = line_column(text_, locator.find(path_));
    throw InputError(file_, line, column, path_string(), what);
  }
  [[noreturn]] void wrong(const Json& j, const std::string& expected) const {
    fail("found " + describe(j) + ", expected " + expected);
  }

  // Path guard: push a key or index for the lifetime of the object.
  struct At {
    Reader& r;
    At(Reader& reader, Step step) : r(reader) { r.path_.push_back(std::move(step)); }
    ~At() { r.path_.pop_back(); }
    At(const At&) = delete;
    At& operator=(const At&) = delete;
  };

  const Json& key(const Json& obj, const char* name) {
    const auto it = obj.find(name);
    if (it == obj.end()) {
      At at(*this, std::string(name));
      fail("missing key, expected it in this object (docs/result-format.md)");
    }
    return *it;
  }
  void require_object(const Json& j, const char* what) {
    if (!j.is_object()) wrong(j, what);
  }
  void require_array(const Json& j) {
    if (!j.is_array()) wrong(j, "an array");
  }

  double number(const Json& j) {
    if (!j.is_number()) wrong(j, "a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) wrong(j, "a finite number");
    return v;
  }
  // Measures write NaN and infinities as null.
  double number_or_null(const Json& j) {
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    return number(j);
  }
  int integer(const Json& j, long long lo, long long hi) {
    if (!j.is_number_integer()) wrong(j, "an integer");
    const long long v = j.get<long long>();
    if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(hi))
      wrong(j, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    if (v < lo || v > hi)
      wrong(j, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }
  bool boolean(const Json& j) {
    if (!j.is_boolean()) wrong(j, "true or false");
    return j.get<bool>();
  }
  std::string string(const Json& j) {
    if (!j.is_string()) wrong(j, "a string");
    return j.get<std::string>();
  }

  double number_at(const Json& obj, const char* name) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return number(v);
  }
  double number_or_null_at(const Json& obj, const char* name) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return number_or_null(v);
  }
  int integer_at(const Json& obj, const char* name, long long lo, long long hi) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return integer(v, lo, hi);
  }
  std::string string_at(const Json& obj, const char* name) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return string(v);
  }
  bool boolean_at(const Json& obj, const char* name) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return boolean(v);
  }

  // An array of numbers; `size` < 0: any size.
  Eigen::VectorXd vector(const Json& j, Eigen::Index size) {
    require_array(j);
    if (size >= 0 && static_cast<Eigen::Index>(j.size()) != size)
      wrong(j, "an array of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (size_t i = 0; i < j.size(); ++i) {
      At at(*this, i);
      v[static_cast<Eigen::Index>(i)] = number(j[i]);
    }
    return v;
  }
  Eigen::VectorXd vector_at(const Json& obj, const char* name, Eigen::Index size) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    return vector(v, size);
  }
  // One array of `rows` numbers per column; `cols` < 0: any count.
  Eigen::MatrixXd columns_at(const Json& obj, const char* name, Eigen::Index rows, Eigen::Index cols) {
    const Json& j = key(obj, name);
    At at(*this, std::string(name));
    require_array(j);
    if (cols >= 0 && static_cast<Eigen::Index>(j.size()) != cols)
      wrong(j, "an array of " + std::to_string(cols) + " samples (one per time)");
    Eigen::MatrixXd m(rows, static_cast<Eigen::Index>(j.size()));
    for (size_t i = 0; i < j.size(); ++i) {
      At at_i(*this, i);
      m.col(static_cast<Eigen::Index>(i)) = vector(j[i], rows);
    }
    return m;
  }
  // {q, qd, qdd}, each of `size` (or, with allow_empty, all three empty).
  JointState state_at(const Json& obj, const char* name, Eigen::Index size, bool allow_empty = false) {
    const Json& j = key(obj, name);
    At at(*this, std::string(name));
    require_object(j, "an object {\"q\", \"qd\", \"qdd\"}");
    if (allow_empty) {
      const Json& q = key(j, "q");
      if (q.is_array() && q.empty()) size = 0;
    }
    return {vector_at(j, "q", size), vector_at(j, "qd", size), vector_at(j, "qdd", size)};
  }

  // An enum by its to_string name; the values are 0..count−1.
  template <typename E, typename ToString>
  E enum_at(const Json& obj, const char* name, int count, ToString to_str) {
    const Json& v = key(obj, name);
    At at(*this, std::string(name));
    const std::string s = string(v);
    std::string names;
    for (int k = 0; k < count; ++k) {
      const std::string candidate(to_str(static_cast<E>(k)));
      if (candidate == s) return static_cast<E>(k);
      names += (k ? ", " : "") + candidate;
    }
    wrong(v, "one of " + names);
  }

  // The kind of a failed movement from its "nlp" (failure_nlp_field). The kinds without one
  // are told apart by the planner's reason: a dense check that nothing repairs, or else a
  // task that names what the scene lacks.
  FailureKind failure_kind(const Json& failure, const std::string& reason) {
    const Json& nlp_value = key(failure, "nlp");
    At at(*this, std::string("nlp"));
    const std::string nlp = string(nlp_value);
    if (nlp.empty()) {
      const bool collision = reason.rfind("dense check", 0) == 0 ||
                             reason.rfind("direct movement fails the check", 0) == 0;
      return collision ? FailureKind::kCollision : FailureKind::kTaskInput;
    }
    std::string names;
    for (FailureKind k : {FailureKind::kHandPosture, FailureKind::kTargetPosture, FailureKind::kTiming,
                          FailureKind::kHandOff, FailureKind::kBouncePosture, FailureKind::kViaPostures}) {
      if (failure_nlp_field(k) == nlp) return k;
      names += (names.empty() ? "\"" : ", \"") + std::string(failure_nlp_field(k)) + "\"";
    }
    wrong(nlp_value, "one of " + names + " or \"\"");
  }

  std::string path_string() const {
    std::string out;
    for (const Step& s : path_) {
      if (const auto* k = std::get_if<std::string>(&s)) {
        if (!out.empty()) out += '.';
        out += *k;
      } else {
        out += '[' + std::to_string(std::get<size_t>(s)) + ']';
      }
    }
    return out;
  }

  ResultDocument document(const Json& root);

 private:
  Measures measures(const Json& j);
  NlpRecord nlp(const Json& j);
  TimingResult timing(const Json& j, int dof);
  PhaseResult phase(const Json& j, int dof);
  MovementResult movement(const Json& j, int dof);

  const std::string& text_;
  const std::string& file_;
  Path path_;
};

Measures Reader::measures(const Json& j) {
  require_object(j, "an object of measures or null");
  Measures m;
  m.njs = number_or_null_at(j, "njs");
  m.njs_chord = number_or_null_at(j, "njs_chord");
  m.nmu = integer_at(j, "nmu", 0, std::numeric_limits<int>::max());
  m.ldlj = number_or_null_at(j, "ldlj");
  m.sparc = number_or_null_at(j, "sparc");
  m.duration = number_or_null_at(j, "duration");
  m.path_length = number_or_null_at(j, "path_length");
  m.chord_length = number_or_null_at(j, "chord_length");
  m.peak_speed = number_or_null_at(j, "peak_speed");
  m.peak_speed_time = number_or_null_at(j, "peak_speed_time");
  return m;
}

NlpRecord Reader::nlp(const Json& j) {
  require_object(j, "an NLP record object");
  NlpRecord r;
  r.name = string_at(j, "name");
  r.phase = string_at(j, "phase");
  r.status = enum_at<SolveStatus>(j, "status", 8, [](SolveStatus s) { return to_string(s); });
  r.variables = integer_at(j, "variables", 0, std::numeric_limits<int>::max());
  r.constraints = integer_at(j, "constraints", 0, std::numeric_limits<int>::max());
  r.iterations = integer_at(j, "iterations", 0, std::numeric_limits<int>::max());
  // Written since session 4; older results are read without them.
  if (j.contains("backend"))
    r.backend = enum_at<SolverBackend>(j, "backend", 2, [](SolverBackend b) { return to_string(b); });
  if (j.contains("fallbacks"))
    r.fallbacks = integer_at(j, "fallbacks", 0, std::numeric_limits<int>::max());
  r.objective = number_or_null_at(j, "objective");
  r.max_violation = number_or_null_at(j, "max_violation");
  r.solve_ms = number_at(j, "solve_ms");
  return r;
}

TimingResult Reader::timing(const Json& j, int dof) {
  require_object(j, "the timing object");
  TimingResult t;
  t.status = enum_at<TimingStatus>(j, "status", 4, [](TimingStatus s) { return to_string(s); });
  t.steps = integer_at(j, "steps", 0, std::numeric_limits<int>::max());
  t.duration = number_at(j, "duration");
  t.initial_time_step = number_at(j, "initial_time_step");
  t.time_step = number_at(j, "time_step");
  t.final_duration = number_at(j, "final_duration");
  t.rounds = integer_at(j, "rounds", 0, std::numeric_limits<int>::max());
  t.peak_velocity = vector_at(j, "peak_velocity", dof);
  t.peak_acceleration = vector_at(j, "peak_acceleration", dof);
  t.limits_met = t.status == TimingStatus::kOk || t.status == TimingStatus::kZeroMovement;
  return t;
}

PhaseResult Reader::phase(const Json& j, int dof) {
  require_object(j, "a phase object");
  const std::string name = string_at(j, "name");
  const PhaseKind kind = enum_at<PhaseKind>(j, "kind", 6, [](PhaseKind k) { return to_string(k); });
  const double start_time = number_at(j, "start_time");
  const double T = number_at(j, "duration");
  if (!(T > 0.0)) {
    At at(*this, std::string("duration"));
    wrong(key(j, "duration"), "a duration > 0 s");
  }
  integer_at(j, "steps", 0, std::numeric_limits<int>::max());
  const bool bounce_used = boolean_at(j, "bounce_used");
  double min_clearance = 0.0;
  {
    const Json& mc = key(j, "min_clearance");
    At at(*this, std::string("min_clearance"));
    min_clearance = mc.is_null() ? std::numeric_limits<double>::infinity() : number(mc);
  }
  const std::string min_clearance_pair = string_at(j, "min_clearance_pair");
  const double held_tilt = j.contains("held_tilt") ? number_at(j, "held_tilt") : 0.0;
  TimingResult timing_result;
  {
    const Json& tj = key(j, "timing");
    At at(*this, std::string("timing"));
    timing_result = timing(tj, dof);
  }
  const JointState start = state_at(j, "start_state", dof);
  const JointState target = state_at(j, "target_state", dof);
  std::optional<Bounce> bounce;
  {
    const Json& b = key(j, "bounce");
    At at(*this, std::string("bounce"));
    const bool needs = kind == PhaseKind::kComposite || kind == PhaseKind::kBackAndForth;
    if (needs && !b.is_object())
      wrong(b, "{\"q\", \"t_b\"} for a " + std::string(to_string(kind)) + " phase");
    if (b.is_object()) {
      Bounce bb;
      bb.q = vector_at(b, "q", dof);
      bb.t_b = number_at(b, "t_b");
      if (!(bb.t_b > 0.0 && bb.t_b < 1.0)) {
        At at_t(*this, std::string("t_b"));
        wrong(key(b, "t_b"), "t_b in (0, 1)");
      }
      bounce = bb;
    } else if (!b.is_null()) {
      wrong(b, "an object {\"q\", \"t_b\"} or null");
    }
  }
  // A via phase's via-postures and times (older results have no "via" key: no via phases).
  Eigen::MatrixXd via_q;
  Eigen::VectorXd via_t;
  {
    const bool needs = kind == PhaseKind::kVia;
    const bool has = j.contains("via") && !j.at("via").is_null();
    if (needs && !has) {
      At at(*this, std::string("via"));
      wrong(j.contains("via") ? j.at("via") : j, "{\"q\", \"t\"} for a via phase");
    }
    if (has) {
      const Json& v = key(j, "via");
      At at(*this, std::string("via"));
      require_object(v, "an object {\"q\", \"t\", \"pieces\"} or null");
      via_t = vector_at(v, "t", -1);
      via_q = columns_at(v, "q", dof, via_t.size());
    }
  }
  // The closed form, rebuilt as docs/result-format.md says.
  std::optional<Phase> phase;
  try {
    switch (kind) {
      case PhaseKind::kDirect: phase = Phase::direct(start, target, T); break;
      case PhaseKind::kComposite: phase = Phase::composite(start, target, *bounce, T); break;
      case PhaseKind::kBackAndForth: phase = Phase::back_and_forth(start.q, *bounce, T); break;
      case PhaseKind::kApproach: phase = Phase::approach(start.q, target.q, T); break;
      case PhaseKind::kRetreat: phase = Phase::retreat(start.q, target.q, T); break;
      case PhaseKind::kVia: phase = Phase::via(start, target, via_q, via_t, T); break;
    }
  } catch (const std::exception& e) {
    fail("cannot rebuild the " + std::string(to_string(kind)) + " closed form: " + e.what());
  }
  // It must reproduce the states it was written with (they are the phase at 0 and T).
  const JointState rebuilt[2] = {phase->start_state(), phase->end_state()};
  const JointState* written[2] = {&start, &target};
  const char* state_names[2] = {"start_state", "target_state"};
  for (int e = 0; e < 2; ++e) {
    const Eigen::VectorXd* w[3] = {&written[e]->q, &written[e]->qd, &written[e]->qdd};
    const Eigen::VectorXd* r[3] = {&rebuilt[e].q, &rebuilt[e].qd, &rebuilt[e].qdd};
    const char* parts[3] = {"q", "qd", "qdd"};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < dof; ++k) {
        const double a = (*w[c])[k], b = (*r[c])[k];
        if (!(std::abs(a - b) <= 1e-6 + 1e-6 * std::abs(b))) {
          At at1(*this, std::string(state_names[e]));
          At at2(*this, std::string(parts[c]));
          At at3(*this, static_cast<size_t>(k));
          std::ostringstream out;
          out.precision(17);
          out << "found " << a << ", but the " << to_string(kind)
              << " closed form of this phase gives " << b << " there";
          fail(out.str());
        }
      }
  }
  // The planner's samples and palm path, as written.
  SampledTrajectory samples;
  Eigen::Matrix3Xd palm;
  {
    const Json& sj = key(j, "samples");
    At at(*this, std::string("samples"));
    require_object(sj, "the samples object {\"t\", \"q\", \"qd\", \"qdd\"}");
    samples.t = vector_at(sj, "t", -1);
    const Eigen::Index n = samples.t.size();
    samples.q = columns_at(sj, "q", dof, n);
    samples.qd = columns_at(sj, "qd", dof, n);
    samples.qdd = columns_at(sj, "qdd", dof, n);
    // Jerk is not written: from the closed form.
    samples.qddd.resize(dof, n);
    JointSample js;
    for (Eigen::Index i = 0; i < n; ++i) {
      phase->evaluate(std::clamp(samples.t[i], 0.0, T), js);
      samples.qddd.col(i) = js.qddd;
    }
  }
  palm = columns_at(j, "palm", 3, samples.t.size());
  return PhaseResult{name,     *phase,      timing_result, start_time,         samples,
                     palm,     bounce_used, min_clearance, min_clearance_pair, held_tilt};
}

MovementResult Reader::movement(const Json& j, int dof) {
  require_object(j, "a movement object");
  MovementResult m;
  m.name = string_at(j, "name");
  m.type = enum_at<MovementType>(j, "type", 3, [](MovementType t) { return to_string(t); });
  {
    const Json& st = key(j, "status");
    At at(*this, std::string("status"));
    const std::string s = string(st);
    if (s != "ok" && s != "failed" && s != "deadline")
      wrong(st, "\"ok\", \"failed\" or \"deadline\"");
    m.failure = s == "ok" ? FailureKind::kNone : s == "deadline" ? FailureKind::kDeadline : FailureKind::kNotPlanned;
  }
  {
    const Json& f = key(j, "failure");
    At at(*this, std::string("failure"));
    if (m.ok() && !f.is_null()) wrong(f, "null for a movement with status ok");
    if (!m.ok()) {
      require_object(f, "an object {\"phase\", \"nlp\", \"reason\"} for a failed movement");
      m.failure_phase = string_at(f, "phase");
      string_at(f, "nlp");  // a string, checked in the order of the fields
      m.failure_reason = string_at(f, "reason");
      if (!m.deadline_passed()) m.failure = failure_kind(f, m.failure_reason);
    }
  }
  if (j.contains("strategy") && !j.at("strategy").is_null()) {
    At at(*this, std::string("strategy"));
    m.strategy = string(j.at("strategy"));
  }
  m.solve_ms = number_at(j, "solve_ms");
  m.retreat_ends_at_rest = boolean_at(j, "retreat_ends_at_rest");
  if (j.contains("tilt") && !j.at("tilt").is_null()) {
    const Json& tj = j.at("tilt");
    At at(*this, std::string("tilt"));
    require_object(tj, "an object {\"object\", \"allowed\", \"largest\"} or null");
    m.tilt = TiltRecord{string_at(tj, "object"), number_at(tj, "allowed"), number_at(tj, "largest")};
  }
  for (const char* name : {"measures", "measures_all_phases"}) {
    const Json& mj = key(j, name);
    At at(*this, std::string(name));
    if (!mj.is_null())
      (std::strcmp(name, "measures") == 0 ? m.measures : m.measures_all_phases) = measures(mj);
  }
  m.end_state = state_at(j, "end_state", dof, true);
  if (j.contains("nlps_reused"))  // results written before it existed have none
    m.nlps_reused = integer_at(j, "nlps_reused", 0, std::numeric_limits<int>::max());
  {
    const Json& nj = key(j, "nlps");
    At at(*this, std::string("nlps"));
    require_array(nj);
    for (size_t i = 0; i < nj.size(); ++i) {
      At at_i(*this, i);
      m.nlps.push_back(nlp(nj[i]));
    }
  }
  {
    const Json& pj = key(j, "phases");
    At at(*this, std::string("phases"));
    require_array(pj);
    if (!m.ok() && !pj.empty()) wrong(pj, "no phases for a failed movement");
    for (size_t i = 0; i < pj.size(); ++i) {
      At at_i(*this, i);
      m.phases.push_back(phase(pj[i], dof));
    }
  }
  if (m.ok() && m.strategy.empty()) m.strategy = movement_strategy(m);  // written before it existed
  return m;
}

ResultDocument Reader::document(const Json& root) {
  if (!root.is_object()) wrong(root, "a JSON object (a hump.result/1 document)");
  ResultDocument doc;
  doc.schema = string_at(root, "schema");
  if (doc.schema != kResultSchema) {
    At at(*this, std::string("schema"));
    wrong(key(root, "schema"), std::string("\"") + kResultSchema + "\"");
  }
  {
    const Json& u = key(root, "units");
    At at(*this, std::string("units"));
    require_object(u, "the units object");
    for (const auto& [name, unit] : {std::pair{"length", "m"}, {"angle", "rad"}, {"time", "s"}}) {
      const std::string s = string_at(u, name);
      if (s != unit) {
        At at_u(*this, std::string(name));
        wrong(key(u, name), std::string("\"") + unit + "\"");
      }
    }
  }
  doc.robot = string_at(root, "robot");
  doc.scenario = string_at(root, "scenario");
  doc.dof = integer_at(root, "dof", 1, 1000);
  doc.arm_dof = integer_at(root, "arm_dof", 1, doc.dof);
  {
    const Json& st = key(root, "status");
    At at(*this, std::string("status"));
    const std::string s = string(st);
    if (s != "ok" && s != "failed") wrong(st, "\"ok\" or \"failed\"");
    doc.ok = s == "ok";
  }
  doc.plan.solve_ms = number_at(root, "solve_ms");
  doc.start_posture = vector_at(root, "start_posture", doc.dof);
  {
    const Json& mj = key(root, "movements");
    At at(*this, std::string("movements"));
    require_array(mj);
    for (size_t i = 0; i < mj.size(); ++i) {
      At at_i(*this, i);
      doc.plan.movements.push_back(movement(mj[i], doc.dof));
    }
  }
  if (doc.ok != doc.plan.ok()) {
    At at_s(*this, std::string("status"));
    fail(std::string("found \"") + (doc.ok ? "ok" : "failed") + "\", but the movements say " +
         (doc.plan.ok() ? "\"ok\"" : "\"failed\""));
  }
  return doc;
}

}  // namespace

ResultDocument read_result_string(const std::string& text, const std::string& display_name) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte: 1-based offset of the character where parsing stopped.
    const auto [line, column] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    // Keep nlohmann's reason, drop its prefix and its own location.
    const size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(display_name, line, column, "", "not valid JSON: " + what);
  } catch (const Json::exception& e) {
    // A number too large for a double ("number overflow parsing '1e999'"): at that token.
    std::string what = e.what();
    const size_t colon = what.find("] ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    size_t offset = 0;
    const size_t q0 = what.find('\''), q1 = what.rfind('\'');
    if (q0 != std::string::npos && q1 > q0) {
      const size_t at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos) offset = at;
    }
    const auto [line, column] = line_column(text, offset);
    throw InputError(display_name, line, column, "", "not valid JSON: " + what);
  }
  Reader reader(text, display_name);
  return reader.document(root);
}

ResultDocument read_result_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, 0, "", "cannot read the file");
  return read_result_string(buffer.str(), path);
}

}  // namespace hump
