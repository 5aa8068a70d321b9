#include "osmag/model/convert.hpp"

#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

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
                if (tag.key == "osmAG:id") taken.emplace(tag.value);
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

/// One convert_references call: ids assigned first, then every reference rewritten.
class Converter {
public:
    Converter(io::Document& document, const AreaGraph& graph, const ConvertOptions& options)
        : document_(document), graph_(graph), options_(options), area_ids_(graph.areas().size()),
          assigned_(graph.areas().size(), false) {
        for (const auto& area : graph.areas()) area_ids_[area.index] = area.osmag_id;
    }

    ConvertReport run() {
        if (options_.assign_ids) assign_ids();
        for (const auto& area : graph_.areas()) {
            rewrite(area.parent_ref, area.levels, {"osmAG:parent", area.way, area.way_id, area.line});
        }
        for (const auto& passage : graph_.passages()) {
            rewrite(passage.from, passage.levels, {"osmAG:from", passage.way, passage.way_id, passage.line});
            rewrite(passage.to, passage.levels, {"osmAG:to", passage.way, passage.way_id, passage.line});
        }
        return std::move(report_);
    }

private:
    /// The tag holding a reference.
    struct Holder {
        const char* key;
        std::size_t way;
        io::ElementId way_id;
        int line;
    };

    /// Ids of the areas after assignment: existing, or new; new ones are unique by
    /// construction, so a reference written with one resolves back to its area.
    void assign_ids() {
        auto taken = taken_texts(document_, graph_);
        for (const auto& area : graph_.areas()) {
            if (!area.osmag_id.empty()) continue;
            area_ids_[area.index] = fresh_id('a', area.way_id, taken);
            assigned_[area.index] = true;
            document_.ways.at(area.way).set_tag("osmAG:id", area_ids_[area.index]);
            ++report_.ids_assigned;
        }
        for (const auto& passage : graph_.passages()) {
            if (!passage.osmag_id.empty()) continue;
            document_.ways.at(passage.way).set_tag("osmAG:id", fresh_id('p', passage.way_id, taken));
            ++report_.ids_assigned;
        }
    }

    void warn(const char* code, std::string message, const Holder& holder) {
        report_.diagnostics.add(Diagnostic::warning(code, std::move(message))
                                    .about(way_ref(holder.way_id))
                                    .in(document_.source_name, holder.line));
    }

    void rewrite(const Reference& reference, const LevelSet& levels, const Holder& holder) {
        if (reference.method == RefMethod::none) return;
        const std::string what = std::string(holder.key) + " '" + reference.text + "' of " + way_ref(holder.way_id);
        if (!reference.resolved()) {
            warn("convert.unresolved", what + " is " + to_string(reference.method) + " and is kept as written", holder);
            return;
        }
        const Area& target = graph_.area(reference.target);
        const auto text = text_for(target, levels, what, holder);
        if (!text || *text == reference.text) return;
        document_.ways.at(holder.way).set_tag(holder.key, *text);
        ++report_.rewritten;
    }

    /// The reference to `target` in the chosen style, or nullopt (with a warning) when
    /// there is none or it would not resolve back to `target` from `levels`.
    std::optional<std::string> text_for(const Area& target, const LevelSet& levels, const std::string& what,
                                        const Holder& holder) {
        const auto resolves_back = [&](const std::string& text) {
            return graph_.resolve(text, levels).target == target.index;
        };
        std::string text;
        bool resolves = false;
        switch (options_.style) {
            case RefStyle::way_id:
                text = std::to_string(target.way_id);
                resolves = resolves_back(text);
                break;
            case RefStyle::osmag_id:
                text = area_ids_[target.index];
                if (text.empty()) {
                    warn("convert.no_osmag_id",
                         what + " is kept: its area " + way_ref(target.way_id) + " has no osmAG:id (use assign_ids)",
                         holder);
                    return std::nullopt;
                }
                resolves = assigned_[target.index] || resolves_back(text);
                break;
            case RefStyle::name:
                text = target.name;
                if (text.empty()) {
                    warn("convert.no_name", what + " is kept: its area " + way_ref(target.way_id) + " has no name",
                         holder);
                    return std::nullopt;
                }
                if (!resolves_back(text)) {
                    warn("convert.name_not_unique",
                         what + " is kept: the name '" + text + "' of " + way_ref(target.way_id) +
                             " does not single it out from the referrer's level",
                         holder);
                    return std::nullopt;
                }
                resolves = true;
                break;
        }
        if (!resolves) {
            warn("convert.not_resolvable",
                 what + " is kept: '" + text + "' as " + style_name(options_.style) + " would not resolve to " +
                     way_ref(target.way_id),
                 holder);
            return std::nullopt;
        }
        return text;
    }

    io::Document& document_;
    const AreaGraph& graph_;
    const ConvertOptions& options_;
    ConvertReport report_;
    std::vector<std::string> area_ids_;
    std::vector<bool> assigned_;
};

}  // namespace

ConvertReport convert_references(io::Document& document, const AreaGraph& graph, const ConvertOptions& options) {
    return Converter(document, graph, options).run();
}

}  // namespace osmag::model
