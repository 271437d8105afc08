#include "render/Validation.h"

#include <algorithm>
#include <iterator>

#include "core/Log.h"

namespace rtgi::render {
namespace {

struct Row {
    ValidationError error;
    std::string_view id;
    ValidationSeverity severity;
    std::string_view meaning;
};

constexpr Row kRows[] = {
#define RTGI_VALIDATION_ROW(name, number, suffix, sev, text) \
    {ValidationError::name, "RTGI-V-" suffix, ValidationSeverity::sev, text},
    RTGI_VALIDATION_ERRORS(RTGI_VALIDATION_ROW)
#undef RTGI_VALIDATION_ROW
};

constexpr bool numbersAndIdsUnique() {
    for (std::size_t i = 0; i < std::size(kRows); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (kRows[i].error == kRows[j].error || kRows[i].id == kRows[j].id) return false;
    return true;
}
static_assert(numbersAndIdsUnique(), "two rows of RTGI_VALIDATION_ERRORS share a number or an id");

const Row* find(ValidationError e) {
    for (const Row& r : kRows)
        if (r.error == e) return &r;
    return nullptr;
}

} // namespace

std::string_view id(ValidationError e) {
    const Row* r = find(e);
    return r ? r->id : "RTGI-V-UNKNOWN";
}

std::string_view meaning(ValidationError e) {
    const Row* r = find(e);
    return r ? r->meaning : "an id outside the table";
}

ValidationSeverity severity(ValidationError e) {
    const Row* r = find(e);
    return r ? r->severity : ValidationSeverity::Error;
}

std::vector<ValidationError> allValidationErrors() {
    std::vector<ValidationError> out;
    for (const Row& r : kRows) out.push_back(r.error);
    return out;
}

bool CValidation::fail(ValidationError e, std::string_view detail) {
    errors_.push_back(e);
    // Keep the record bounded: a per-frame mistake must not grow memory without end.
    if (errors_.size() > 4096) errors_.erase(errors_.begin(), errors_.begin() + 2048);
    std::string line(id(e));
    line += ": ";
    line += detail;
    if (severity(e) == ValidationSeverity::Warning) logWarning(line);
    else logError(line);
    return false;
}

std::size_t CValidation::count(ValidationError e) const {
    return std::size_t(std::count(errors_.begin(), errors_.end(), e));
}

} // namespace rtgi::render
