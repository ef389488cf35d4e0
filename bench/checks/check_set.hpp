#pragma once
// A set of checks' budgets, one definition struct per check (each with kName, kAbout,
// describe() and validate(), and a makeCheck() factory): the scenario's `checks:` section, its
// documentation, its validation and the run's list of checks all come from the one list in
// check_list.hpp.

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "bench/checks/check.hpp"

namespace hil::bench {

// A check whose definition says kFramesOnly = true reads frames alone; any other may compare
// with the plant's truth (the safe default for a new check).
template <class Def>
constexpr bool framesOnly() {
  if constexpr (requires { Def::kFramesOnly; }) return Def::kFramesOnly;
  else return false;
}

template <class... Defs>
class CheckSet {
 public:
  template <class Def>
  Def& get() { return std::get<Def>(defs_); }
  template <class Def>
  const Def& get() const { return std::get<Def>(defs_); }

  template <class A>
  void describe(A& a) {
    (a.section(Defs::kName, std::get<Defs>(defs_), Defs::kAbout), ...);
  }
  // Throws ConfigError at `at`.<check>.<key>.
  void validate(const std::string& at = "checks") const {
    (std::get<Defs>(defs_).validate(at + "." + Defs::kName), ...);
  }
  // Every enabled check, in list order (the report's order). Without the plant's truth (an
  // offline re-check of frames alone) a check that needs it is made not judged: only those whose
  // definition says kFramesOnly judge.
  std::vector<std::unique_ptr<Check>> make(const CheckContext& context, bool with_truth = true) const {
    std::vector<std::unique_ptr<Check>> out;
    const auto add = [&]<class Def>(const Def& def) {
      if (!def.enabled) return;
      if (with_truth || framesOnly<Def>()) out.push_back(makeCheck(def, context));
      else out.push_back(notJudged(Def::kName, "no truth (the run's truth.bin) to compare with"));
    };
    (add(std::get<Defs>(defs_)), ...);
    return out;
  }

 private:
  std::tuple<Defs...> defs_;
};

}  // namespace hil::bench
