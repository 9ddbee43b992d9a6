// The list of registered cases.
#include "cases/registry.hpp"

namespace sph::cases {

const std::vector<CaseInfo>& registeredCases() {
    static const std::vector<CaseInfo> cases{damBreakCase(), hydrostaticTankCase(), transomCase(),
                                             transomFn2Case(), transomFn25Case()};
    return cases;
}

const CaseInfo* findCase(const std::string& name) {
    for (const CaseInfo& c : registeredCases())
        if (c.name == name) return &c;
    return nullptr;
}

} // namespace sph::cases
