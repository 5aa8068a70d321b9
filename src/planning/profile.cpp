// Robot profiles: built-ins, JSON files and their CostModel.
#include "osmag/planning/profile.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "osmag/model/levels.hpp"

namespace osmag::planning {

bool TagMatch::matches(const io::Element& element) const noexcept {
    const auto found = element.tag(key);
    return found && (value == "*" || *found == value);
}

namespace {

const io::Element& area_element(const model::AreaGraph& graph, AreaIndex area) {
    return graph.document().ways.at(graph.area(area).way);
}
const io::Element& passage_element(const model::AreaGraph& graph, PassageIndex passage) {
    return graph.document().ways.at(graph.passage(passage).way);
}

bool applies(const TagRule& rule, Scope scope, const io::Element& element) {
    return (rule.scope == Scope::any || rule.scope == scope) && rule.match.matches(element);
}

/// kerb:height / step:height in metres ("0.12", "0.12 m", "12 cm"); nullopt when absent
/// or unreadable.
std::optional<double> step_height(const io::Element& element) {
    std::optional<double> highest;
    for (const char* key : {"kerb:height", "step:height"}) {
        const auto text = element.tag(key);
        if (!text) continue;
        std::string t(*text);
        double scale = 1.0;
        if (t.size() > 2 && t.compare(t.size() - 2, 2, "cm") == 0) {
            scale = 0.01;
            t.resize(t.size() - 2);
        }
        while (!t.empty() && t.back() == ' ') t.pop_back();
        std::optional<double> value = model::parse_height(t);
        if (!value && (t == "0" || t == "0.0")) value = 0.0;
        if (value) highest = std::max(highest.value_or(0.0), *value * scale);
    }
    return highest;
}

bool forbidden_by(const Profile& profile, Scope scope, const io::Element& element) {
    for (const auto& rule : profile.forbidden)
        if (applies(rule, scope, element)) return true;
    if (const auto step = step_height(element); step && *step > profile.max_step_m) return true;
    return false;
}

Profile pedestrian() {
    Profile p;
    p.name = "pedestrian";
    p.speed_mps = 1.4;
    p.stairs_speed_mps = 0.6;
    p.elevator_wait_s = 20.0;
    p.elevator_speed_mps = 1.0;
    p.factors = {{Scope::area, {"surface", "grass"}, 1.2}, {Scope::area, {"surface", "sand"}, 1.5}};
    return p;
}

Profile wheeled() {
    Profile p;
    p.name = "wheeled";
    p.speed_mps = 1.0;
    p.stairs_speed_mps.reset();
    p.elevator_wait_s = 30.0;
    p.elevator_speed_mps = 1.0;
    p.radius_m = 0.0;
    p.max_step_m = 0.03;
    p.forbidden_area_types = {"stairs"};
    p.forbidden = {{Scope::any, {"highway", "steps"}, 1.0},
                   {Scope::passage, {"door", "revolving"}, 1.0},
                   {Scope::any, {"wheelchair", "no"}, 1.0}};
    p.factors = {{Scope::area, {"surface", "grass"}, 3.0},
                 {Scope::area, {"surface", "gravel"}, 2.0},
                 {Scope::area, {"surface", "sand"}, 5.0}};
    p.penalties_s = {{Scope::passage, {"door", "hinged"}, 5.0}, {Scope::passage, {"door", "push"}, 5.0},
                     {Scope::passage, {"door", "pull"}, 8.0}, {Scope::passage, {"door", "sliding"}, 2.0}};
    return p;
}

Profile legged() {
    Profile p;
    p.name = "legged";
    p.speed_mps = 0.8;
    p.stairs_speed_mps = 0.3;
    p.elevator_wait_s = 30.0;
    p.elevator_speed_mps = 1.0;
    p.max_step_m = 0.25;
    p.forbidden = {{Scope::passage, {"door", "revolving"}, 1.0}};
    p.factors = {{Scope::area, {"surface", "grass"}, 1.5}, {Scope::area, {"surface", "sand"}, 2.0}};
    p.penalties_s = {{Scope::passage, {"door", "hinged"}, 10.0}, {Scope::passage, {"door", "push"}, 10.0},
                     {Scope::passage, {"door", "pull"}, 20.0}};
    return p;
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw ProfileError(source + ": " + what);
}

double positive(const nlohmann::json& value, const std::string& key, const std::string& source,
                bool allow_zero = false) {
    if (!value.is_number()) fail(source, "\"" + key + "\" must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
        fail(source, "\"" + key + "\" must be " + (allow_zero ? ">= 0" : "> 0"));
    return v;
}

Scope parse_scope(const nlohmann::json& text, const std::string& source) {
    if (!text.is_string()) fail(source, "\"on\" must be \"area\", \"passage\" or \"any\"");
    const auto s = text.get<std::string>();
    if (s == "area") return Scope::area;
    if (s == "passage") return Scope::passage;
    if (s == "any") return Scope::any;
    fail(source, "\"on\" must be \"area\", \"passage\" or \"any\", not \"" + s + "\"");
}

std::vector<TagRule> parse_rules(const nlohmann::json& list, const std::string& key,
                                 const char* value_key, Scope default_scope, const std::string& source) {
    if (!list.is_array()) fail(source, "\"" + key + "\" must be an array");
    std::vector<TagRule> rules;
    for (const auto& item : list) {
        if (!item.is_object()) fail(source, "items of \"" + key + "\" must be objects");
        TagRule rule;
        rule.scope = default_scope;
        for (const auto& [k, v] : item.items()) {
            if (k == "key" && v.is_string()) rule.match.key = v.get<std::string>();
            else if (k == "value" && v.is_string()) rule.match.value = v.get<std::string>();
            else if (k == "on") rule.scope = parse_scope(v, source);
            else if (value_key && k == value_key) rule.value = positive(v, key + "." + k, source, true);
            else fail(source, "unknown or mistyped field \"" + k + "\" in \"" + key + "\"");
        }
        if (rule.match.key.empty()) fail(source, "an item of \"" + key + "\" has no \"key\"");
        if (value_key && !item.contains(value_key))
            fail(source, "an item of \"" + key + "\" has no \"" + value_key + "\"");
        rules.push_back(std::move(rule));
    }
    return rules;
}

}  // namespace

const std::vector<std::string>& builtin_profile_names() {
    static const std::vector<std::string> names{"pedestrian", "wheeled", "legged"};
    return names;
}

std::optional<Profile> builtin_profile(const std::string& name) {
    if (name == "pedestrian") return pedestrian();
    if (name == "wheeled") return wheeled();
    if (name == "legged") return legged();
    return std::nullopt;
}

Profile parse_profile(const std::string& json_text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(json_text);
    } catch (const nlohmann::json::parse_error& e) {
        fail(source, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) fail(source, "a profile is a JSON object");
    Profile p;
    if (const auto base = j.find("extends"); base != j.end()) {
        if (!base->is_string()) fail(source, "\"extends\" must be a built-in profile name");
        auto builtin = builtin_profile(base->get<std::string>());
        if (!builtin) fail(source, "\"extends\": unknown built-in profile \"" + base->get<std::string>() + "\"");
        p = *builtin;
    }
    for (const auto& [key, value] : j.items()) {
        if (key == "extends") continue;
        if (key == "name") {
            if (!value.is_string()) fail(source, "\"name\" must be a string");
            p.name = value.get<std::string>();
        } else if (key == "speed_mps") {
            p.speed_mps = positive(value, key, source);
        } else if (key == "stairs_speed_mps") {
            if (value.is_null()) p.stairs_speed_mps.reset();
            else p.stairs_speed_mps = positive(value, key, source);
        } else if (key == "elevator_wait_s") {
            p.elevator_wait_s = positive(value, key, source, true);
        } else if (key == "elevator_speed_mps") {
            p.elevator_speed_mps = positive(value, key, source);
        } else if (key == "radius_m") {
            p.radius_m = positive(value, key, source, true);
        } else if (key == "max_step_m") {
            if (value.is_null()) p.max_step_m = std::numeric_limits<double>::infinity();
            else p.max_step_m = positive(value, key, source, true);
        } else if (key == "forbidden_area_types") {
            if (!value.is_array()) fail(source, "\"forbidden_area_types\" must be an array of strings");
            p.forbidden_area_types.clear();
            for (const auto& t : value) {
                if (!t.is_string()) fail(source, "\"forbidden_area_types\" must be an array of strings");
                p.forbidden_area_types.push_back(t.get<std::string>());
            }
        } else if (key == "forbidden") {
            p.forbidden = parse_rules(value, key, nullptr, Scope::any, source);
        } else if (key == "factors") {
            p.factors = parse_rules(value, key, "factor", Scope::area, source);
            for (const auto& rule : p.factors)
                if (rule.value <= 0) fail(source, "\"factors\": a factor must be > 0");
        } else if (key == "penalties_s") {
            p.penalties_s = parse_rules(value, key, "seconds", Scope::passage, source);
        } else {
            fail(source, "unknown field \"" + key + "\"");
        }
    }
    if (p.name.empty()) p.name = source;
    return p;
}

Profile load_profile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ProfileError(path + ": cannot read the profile file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_profile(text.str(), path);
}

Profile resolve_profile(const std::string& name_or_path) {
    if (auto builtin = builtin_profile(name_or_path)) return *builtin;
    return load_profile(name_or_path);
}

ProfileCostModel::ProfileCostModel(Profile profile) : profile_(std::move(profile)) {
    for (const auto& rule : profile_.factors) min_factor_ = std::min(min_factor_, rule.value);
}

bool ProfileCostModel::area_allowed(const model::AreaGraph& graph, AreaIndex area) const {
    const auto& a = graph.area(area);
    if (!model::is_free_space(a.type)) return false;
    for (const auto& type : profile_.forbidden_area_types)
        if (a.type_text == type || (!a.type_text.empty() && type == model::to_string(a.type))) return false;
    if (a.type == model::AreaType::stairs && !profile_.stairs_speed_mps) return false;
    return !forbidden_by(profile_, Scope::area, area_element(graph, area));
}

std::optional<double> ProfileCostModel::passage_cost(const model::AreaGraph& graph, PassageIndex passage) const {
    const auto& element = passage_element(graph, passage);
    if (forbidden_by(profile_, Scope::passage, element)) return std::nullopt;
    double seconds = 0.0;
    for (const auto& rule : profile_.penalties_s)
        if (applies(rule, Scope::passage, element)) seconds += rule.value;
    return seconds;
}

double ProfileCostModel::passage_time(const model::AreaGraph& graph, PassageIndex passage) const {
    return passage_cost(graph, passage).value_or(0.0);
}

double ProfileCostModel::area_factor(const model::AreaGraph& graph, AreaIndex area) const {
    double factor = 1.0;
    const auto& element = area_element(graph, area);
    for (const auto& rule : profile_.factors)
        if (applies(rule, Scope::area, element)) factor *= rule.value;
    return factor;
}

double ProfileCostModel::segment_seconds(const model::AreaGraph& graph, AreaIndex area,
                                         const TravelSegment& s, double factor) const {
    const double flat = s.horizontal_m / profile_.speed_mps * factor;
    if (s.rise_m == 0.0) return flat;
    if (graph.area(area).type == model::AreaType::stairs && profile_.stairs_speed_mps)
        return std::hypot(s.horizontal_m, s.rise_m) / *profile_.stairs_speed_mps * factor;
    return flat + profile_.elevator_wait_s + std::abs(s.rise_m) / profile_.elevator_speed_mps;
}

std::optional<double> ProfileCostModel::segment_cost(const model::AreaGraph& graph, AreaIndex area,
                                                     const TravelSegment& s) const {
    if (s.rise_m != 0.0 && graph.area(area).type == model::AreaType::stairs && !profile_.stairs_speed_mps)
        return std::nullopt;
    return segment_seconds(graph, area, s, area_factor(graph, area));
}

double ProfileCostModel::segment_time(const model::AreaGraph& graph, AreaIndex area, const TravelSegment& s) const {
    return segment_seconds(graph, area, s, 1.0);
}

double ProfileCostModel::lower_bound_per_metre() const {
    // Every segment cost is at least this times its 3D length: flat and stairs pieces
    // by their factor over their speed; elevator pieces because h·a + |r|·b >= min(a, b)·√(h²+r²).
    double fastest = profile_.speed_mps;
    if (profile_.stairs_speed_mps) fastest = std::max(fastest, *profile_.stairs_speed_mps);
    return std::min(min_factor_ / fastest, 1.0 / std::max(profile_.elevator_speed_mps, profile_.speed_mps / min_factor_));
}

std::shared_ptr<const CostModel> make_cost_model(const Profile& profile) {
    return std::make_shared<ProfileCostModel>(profile);
}

}  // namespace osmag::planning
