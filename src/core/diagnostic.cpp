#include "osmag/core/diagnostic.hpp"

#include <algorithm>

namespace osmag {

const char* to_string(Severity severity) noexcept {
    switch (severity) {
        case Severity::info: return "info";
        case Severity::warning: return "warning";
        case Severity::error: return "error";
    }
    return "error";
}

std::optional<double> Diagnostic::value(const std::string& name) const {
    for (const auto& [key, measured] : values) {
        if (key == name) return measured;
    }
    return std::nullopt;
}

void Diagnostics::append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::size_t Diagnostics::count(Severity severity) const noexcept {
    return static_cast<std::size_t>(std::count_if(
        items_.begin(), items_.end(), [severity](const Diagnostic& d) { return d.severity == severity; }));
}

std::size_t Diagnostics::count(const std::string& code) const noexcept {
    return static_cast<std::size_t>(std::count_if(
        items_.begin(), items_.end(), [&code](const Diagnostic& d) { return d.code == code; }));
}

}  // namespace osmag
