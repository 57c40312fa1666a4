#include "natgrad/learners/summary_bytes.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace natgrad {
namespace {

class Writer {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void PutText(const std::string& text) {
    Put(static_cast<long long>(text.size()));
    out_ += text;
  }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T Get() {
    T value;
    std::memcpy(&value, Take(sizeof value).data(), sizeof value);
    return value;
  }
  // A count of items of at least `each` bytes that follow.
  long long Count(std::size_t each) {
    const auto n = Get<long long>();
    if (n < 0 || static_cast<unsigned long long>(n) > in_.size() / each) {
      throw std::invalid_argument("summary bytes: a count of " + std::to_string(n) + " with " +
                                  std::to_string(in_.size()) + " bytes left");
    }
    return n;
  }
  std::string GetText() {
    const auto n = static_cast<std::size_t>(Count(1));
    return std::string(Take(n));
  }
  void Finish() const {
    if (!in_.empty()) {
      throw std::invalid_argument("summary bytes: " + std::to_string(in_.size()) +
                                  " left over after the summary");
    }
  }

 private:
  std::string_view Take(std::size_t n) {
    if (n > in_.size()) {
      throw std::invalid_argument("summary bytes: " + std::to_string(n) + " bytes wanted, " +
                                  std::to_string(in_.size()) + " left");
    }
    const std::string_view part = in_.substr(0, n);
    in_.remove_prefix(n);
    return part;
  }
  std::string_view in_;
};

}  // namespace

std::string SummaryBytes(const LearnerSummary& summary) {
  Writer w;
  w.Put(static_cast<int>(summary.termination));
  w.Put(summary.resets);
  w.PutText(summary.message);
  w.Put(static_cast<long long>(summary.trace.size()));
  for (const TracePoint& p : summary.trace) {
    w.Put(p.update);
    w.Put(p.samples);
    w.Put(p.seconds);
    w.Put(static_cast<long long>(p.theta.size()));
    for (Eigen::Index k = 0; k < p.theta.size(); ++k) w.Put(p.theta(k));
    w.Put(static_cast<char>(p.J.has_value()));
    if (p.J) w.Put(*p.J);
  }
  return w.Take();
}

LearnerSummary SummaryFromBytes(std::string_view bytes) {
  Reader r(bytes);
  LearnerSummary summary;
  const int termination = r.Get<int>();
  if (termination != static_cast<int>(LearnerTermination::kCompleted) &&
      termination != static_cast<int>(LearnerTermination::kUnstable)) {
    throw std::invalid_argument("summary bytes: unknown termination " +
                                std::to_string(termination));
  }
  summary.termination = static_cast<LearnerTermination>(termination);
  summary.resets = r.Get<long long>();
  summary.message = r.GetText();
  // A point: update, samples, seconds, θ's size, J's flag.
  const long long points = r.Count(4 * sizeof(long long) + 1);
  for (long long k = 0; k < points; ++k) {
    TracePoint p;
    p.update = r.Get<long long>();
    p.samples = r.Get<long long>();
    p.seconds = r.Get<double>();
    p.theta.resize(static_cast<Eigen::Index>(r.Count(sizeof(double))));
    for (Eigen::Index j = 0; j < p.theta.size(); ++j) p.theta(j) = r.Get<double>();
    if (r.Get<char>() != 0) p.J = r.Get<double>();
    summary.trace.push_back(std::move(p));
  }
  r.Finish();
  return summary;
}

}  // namespace natgrad
