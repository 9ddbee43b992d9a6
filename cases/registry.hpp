// The registry of cases: {name, one-line description, factory}.
#pragma once

#include "cases/case.hpp"

#include <vector>

namespace sph::cases {

const std::vector<CaseInfo>& registeredCases();
// The case of that name, or nullptr.
const CaseInfo* findCase(const std::string& name);

CaseInfo hydrostaticTankCase();
CaseInfo damBreakCase();
CaseInfo transomCase();
CaseInfo transomFn2Case();
CaseInfo transomFn25Case();

} // namespace sph::cases
