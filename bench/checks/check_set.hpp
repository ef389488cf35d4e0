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
  // Every enabled check, in list order (the report's order).
  std::vector<std::unique_ptr<Check>> make(const CheckContext& context) const {
    std::vector<std::unique_ptr<Check>> out;
    const auto add = [&](const auto& def) {
      if (def.enabled) out.push_back(makeCheck(def, context));
    };
    (add(std::get<Defs>(defs_)), ...);
    return out;
  }

 private:
  std::tuple<Defs...> defs_;
};

}  // namespace hil::bench
