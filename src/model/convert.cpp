#include "osmag/model/convert.hpp"

#include <unordered_set>

namespace osmag::model {

namespace {

std::string way_ref(io::ElementId id) { return "way/" + std::to_string(id); }

const char* style_name(RefStyle style) noexcept {
    switch (style) {
        case RefStyle::way_id: return "way id";
        case RefStyle::name: return "name";
        case RefStyle::osmag_id: return "osmAG:id";
    }
    return "osmAG:id";
}

/// Every text an assigned id must differ from so that no existing reference changes
/// meaning: osmAG:id values of any element, area names and reference texts.
std::unordered_set<std::string> taken_texts(const io::Document& document, const AreaGraph& graph) {
    std::unordered_set<std::string> taken;
    const auto note_ids = [&taken](const auto& elements) {
        for (const auto& element : elements) {
            for (const auto& tag : element.tags) {
                if (tag.key == "osmAG:id") taken.insert(tag.value);
            }
        }
    };
    note_ids(document.nodes);
    note_ids(document.ways);
    note_ids(document.relations);
    for (const auto& area : graph.areas()) {
        taken.insert(area.name);
        taken.insert(area.parent_ref.text);
    }
    for (const auto& passage : graph.passages()) {
        taken.insert(passage.from.text);
        taken.insert(passage.to.text);
    }
    return taken;
}

std::string fresh_id(char prefix, io::ElementId way_id, std::unordered_set<std::string>& taken) {
    const std::string base = prefix + std::to_string(way_id);
    std::string id = base;
    for (int suffix = 2; taken.count(id); ++suffix) id = base + "_" + std::to_string(suffix);
    taken.insert(id);
    return id;
}

}  // namespace

ConvertReport convert_references(io::Document& document, const AreaGraph& graph, const ConvertOptions& options) {
    ConvertReport report;
    const std::string& file = document.source_name;

    // Ids of the areas after assignment: existing, or new; new ones are unique by
    // construction, so a reference written with one resolves back to its area.
    std::vector<std::string> area_ids(graph.areas().size());
    std::vector<bool> assigned(graph.areas().size(), false);
    for (const auto& area : graph.areas()) area_ids[area.index] = area.osmag_id;
    if (options.assign_ids) {
        auto taken = taken_texts(document, graph);
        for (const auto& area : graph.areas()) {
            if (!area.osmag_id.empty()) continue;
            area_ids[area.index] = fresh_id('a', area.way_id, taken);
            assigned[area.index] = true;
            document.ways.at(area.way).set_tag("osmAG:id", area_ids[area.index]);
            ++report.ids_assigned;
        }
        for (const auto& passage : graph.passages()) {
            if (!passage.osmag_id.empty()) continue;
            document.ways.at(passage.way).set_tag("osmAG:id", fresh_id('p', passage.way_id, taken));
            ++report.ids_assigned;
        }
    }

    const auto warn = [&](const char* code, std::string message, io::ElementId way_id, int line) {
        Diagnostic d;
        d.code = code;
        d.severity = Severity::warning;
        d.message = std::move(message);
        d.elements = {way_ref(way_id)};
        d.file = file;
        d.line = line;
        report.diagnostics.add(std::move(d));
    };

    const auto rewrite = [&](const Reference& reference, const LevelSet& levels, const char* key, std::size_t way,
                             io::ElementId way_id, int line) {
        if (reference.method == RefMethod::none) return;
        const std::string what = std::string(key) + " '" + reference.text + "' of " + way_ref(way_id);
        if (!reference.resolved()) {
            warn("convert.unresolved",
                 what + " is " + to_string(reference.method) + " and is kept as written", way_id, line);
            return;
        }
        const Area& target = graph.area(reference.target);
        std::string text;
        bool resolves_back = false;
        switch (options.style) {
            case RefStyle::way_id:
                text = std::to_string(target.way_id);
                resolves_back = graph.resolve(text, levels).target == target.index;
                break;
            case RefStyle::osmag_id:
                text = area_ids[target.index];
                if (text.empty()) {
                    warn("convert.no_osmag_id",
                         what + " is kept: its area " + way_ref(target.way_id) + " has no osmAG:id (use assign_ids)",
                         way_id, line);
                    return;
                }
                resolves_back = assigned[target.index] || graph.resolve(text, levels).target == target.index;
                break;
            case RefStyle::name:
                text = target.name;
                if (text.empty()) {
                    warn("convert.no_name", what + " is kept: its area " + way_ref(target.way_id) + " has no name",
                         way_id, line);
                    return;
                }
                resolves_back = graph.resolve(text, levels).target == target.index;
                if (!resolves_back) {
                    warn("convert.name_not_unique",
                         what + " is kept: the name '" + text + "' of " + way_ref(target.way_id) +
                             " does not single it out from the referrer's level",
                         way_id, line);
                    return;
                }
                break;
        }
        if (!resolves_back) {
            warn("convert.not_resolvable",
                 what + " is kept: '" + text + "' as " + style_name(options.style) + " would not resolve to " +
                     way_ref(target.way_id),
                 way_id, line);
            return;
        }
        if (text == reference.text) return;
        document.ways.at(way).set_tag(key, text);
        ++report.rewritten;
    };

    for (const auto& area : graph.areas()) {
        rewrite(area.parent_ref, area.levels, "osmAG:parent", area.way, area.way_id, area.line);
    }
    for (const auto& passage : graph.passages()) {
        rewrite(passage.from, passage.levels, "osmAG:from", passage.way, passage.way_id, passage.line);
        rewrite(passage.to, passage.levels, "osmAG:to", passage.way, passage.way_id, passage.line);
    }
    return report;
}

}  // namespace osmag::model
