// merge_documents: ids kept, shared or renumbered; osmAG:ids and names made unique; the
// later inputs' references rewritten to their targets' new values; one root.
#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "osmag/merge/merge.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::merge {
namespace {

using io::ElementId;
using IdMap = std::unordered_map<ElementId, ElementId>;

ElementId mapped(const IdMap& map, ElementId id) {
    const auto found = map.find(id);
    return found == map.end() ? id : found->second;
}

class Combiner {
public:
    explicit Combiner(const std::vector<MergeInput>& inputs) : inputs_(inputs) {
        ElementId lowest = 0;
        for (const auto& input : inputs) {
            for (const auto& n : input.document->nodes) lowest = std::min(lowest, n.id);
            for (const auto& w : input.document->ways) lowest = std::min(lowest, w.id);
            for (const auto& r : input.document->relations) lowest = std::min(lowest, r.id);
        }
        next_fresh_ = lowest - 1;
    }

    MergeResult run() {
        out_.document = *inputs_.front().document;
        out_.document.reindex();
        out_.node_input.assign(out_.document.nodes.size(), 0);
        out_.way_input.assign(out_.document.ways.size(), 0);
        note_first_input();
        for (std::size_t i = 1; i < inputs_.size(); ++i) {
            input_index_ = i;
            add_input(inputs_[i]);
        }
        out_.document.reindex();
        return std::move(out_);
    }

private:
    void note_first_input() {
        const auto& graph = *inputs_.front().graph;
        for (const auto& area : graph.areas()) {
            if (!area.osmag_id.empty()) osmag_ids_.insert(area.osmag_id);
            if (!area.name.empty()) names_.push_back({area.name, area.levels});
        }
        for (const auto& passage : graph.passages())
            if (!passage.osmag_id.empty()) osmag_ids_.insert(passage.osmag_id);
    }

    void add_input(const MergeInput& input) {
        IdMap nodes, ways, relations;
        io::Document& doc = out_.document;
        for (const auto& n : input.document->nodes) {
            const auto* there = doc.find_node(n.id);
            if (there && there->lat == n.lat && there->lon == n.lon && there->tags == n.tags) {
                ++out_.report.shared_nodes;
                continue;
            }
            io::Node copy = n;
            if (there) copy.id = fresh(), nodes[n.id] = copy.id, ++out_.report.renumbered_nodes;
            demote_root(copy, input);
            doc.add_node(std::move(copy));
            out_.node_input.push_back(input_index_);
        }
        std::vector<std::size_t> added;  // input way index → added (or npos)
        for (const auto& w : input.document->ways) {
            io::Way copy = w;
            for (auto& id : copy.nodes) id = mapped(nodes, id);
            const auto* there = doc.find_way(w.id);
            if (there && there->nodes == copy.nodes && there->tags == copy.tags) {
                ++out_.report.shared_ways;
                added.push_back(npos);
                continue;
            }
            if (there) copy.id = fresh(), ways[w.id] = copy.id, ++out_.report.renumbered_ways;
            added.push_back(doc.ways.size());
            doc.add_way(std::move(copy));
            out_.way_input.push_back(input_index_);
        }
        add_relations(input, nodes, ways, relations);
        rename_and_rewrite(input, ways, added);
        for (const auto& extra : input.document->extras)
            if (extra.kind == io::Extra::Kind::comment) doc.extras.push_back(extra);
    }

    void add_relations(const MergeInput& input, const IdMap& nodes, const IdMap& ways, IdMap& relations) {
        io::Document& doc = out_.document;
        const std::size_t first = doc.relations.size();
        for (const auto& r : input.document->relations) {
            io::Relation copy = r;
            for (auto& m : copy.members)
                if (m.type == io::ElementType::node) m.ref = mapped(nodes, m.ref);
                else if (m.type == io::ElementType::way) m.ref = mapped(ways, m.ref);
            const auto* there = doc.find_relation(r.id);
            if (there && there->tags == copy.tags && there->members.size() == copy.members.size() &&
                std::equal(copy.members.begin(), copy.members.end(), there->members.begin(),
                           [](const io::Member& a, const io::Member& b) {
                               return a.type == b.type && a.ref == b.ref && a.role == b.role;
                           })) {
                ++out_.report.shared_relations;
                continue;
            }
            if (there) copy.id = fresh(), relations[r.id] = copy.id, ++out_.report.renumbered_relations;
            doc.add_relation(std::move(copy));
        }
        for (std::size_t k = first; k < doc.relations.size(); ++k)
            for (auto& m : doc.relations[k].members)
                if (m.type == io::ElementType::relation) m.ref = mapped(relations, m.ref);
    }

    void demote_root(io::Node& node, const MergeInput& input) {
        const bool root_attribute = node.attribute("root") != nullptr;
        const auto name = node.tag("name");
        const bool root_name = name && *name == "root";
        if (!root_attribute && !root_name) return;
        node.attributes.erase(std::remove_if(node.attributes.begin(), node.attributes.end(),
                                             [](const io::Attribute& a) { return a.name == "root"; }),
                              node.attributes.end());
        if (root_name) node.remove_tag("name");
        node.raw_start_tag = io::no_raw_tag;
        ++out_.report.roots_demoted;
        out_.report.changes.push_back(input.name + ": node/" + std::to_string(node.id) + " is no longer a root");
    }

    // New osmAG:ids and names for the input's added areas and passages that collide, then
    // every resolved reference of an added way rewritten to its target's new value.
    void rename_and_rewrite(const MergeInput& input, const IdMap& ways, const std::vector<std::size_t>& added) {
        const auto& graph = *input.graph;
        io::Document& doc = out_.document;
        input_ids_.clear();
        for (const auto& area : graph.areas()) input_ids_.insert(area.osmag_id);
        for (const auto& passage : graph.passages()) input_ids_.insert(passage.osmag_id);
        std::unordered_map<model::AreaIndex, std::string> new_id, new_name;
        for (const auto& area : graph.areas()) {
            if (added[area.way] == npos) continue;
            io::Way& way = doc.ways[added[area.way]];
            if (!area.osmag_id.empty()) new_id[area.index] = unique_id(area.osmag_id, way, input);
            if (!area.name.empty()) new_name[area.index] = unique_name(area, way, input);
        }
        for (const auto& passage : graph.passages())
            if (added[passage.way] != npos && !passage.osmag_id.empty())
                unique_id(passage.osmag_id, doc.ways[added[passage.way]], input);
        const auto text_for = [&](const model::Reference& ref) -> std::optional<std::string> {
            if (!ref.resolved()) return std::nullopt;
            const auto& target = graph.area(ref.target);
            switch (ref.method) {
            case model::RefMethod::osmag_id: return new_id.count(target.index) ? new_id[target.index] : target.osmag_id;
            case model::RefMethod::way_id: return std::to_string(mapped(ways, target.way_id));
            case model::RefMethod::name: return new_name.count(target.index) ? new_name[target.index] : target.name;
            default: return std::nullopt;
            }
        };
        const auto rewrite = [&](std::size_t way_index, const char* key, const model::Reference& ref) {
            if (way_index == npos) return;
            const auto text = text_for(ref);
            io::Way& way = doc.ways[way_index];
            if (!text || !way.tag(key) || *way.tag(key) == *text) return;
            way.set_tag(key, *text);
            ++out_.report.references_rewritten;
        };
        for (const auto& area : graph.areas()) rewrite(added[area.way], "osmAG:parent", area.parent_ref);
        for (const auto& passage : graph.passages()) {
            rewrite(added[passage.way], "osmAG:from", passage.from);
            rewrite(added[passage.way], "osmAG:to", passage.to);
        }
        osmag_ids_.insert(new_ids_.begin(), new_ids_.end());
        names_.insert(names_.end(), new_names_.begin(), new_names_.end());
        new_ids_.clear();
        new_names_.clear();
    }

    // Collisions count against earlier inputs only: an input's own repeats stay as they
    // are (validation reports them), and a new value avoids the input's own values too.
    std::string unique_id(const std::string& id, io::Way& way, const MergeInput& input) {
        std::string chosen = id;
        for (int k = 2; osmag_ids_.count(chosen) || (chosen != id && input_ids_.count(chosen)); ++k)
            chosen = id + "-" + std::to_string(k);
        new_ids_.insert(chosen);
        if (chosen != id) {
            way.set_tag("osmAG:id", chosen);
            out_.report.changes.push_back(input.name + ": way/" + std::to_string(way.id) + " osmAG:id '" + id +
                                          "' → '" + chosen + "'");
        }
        return chosen;
    }

    std::string unique_name(const model::Area& area, io::Way& way, const MergeInput& input) {
        const auto taken = [&](const std::string& name) {
            return std::any_of(names_.begin(), names_.end(), [&](const auto& other) {
                return other.first == name && (other.second.intersects(area.levels) || other.second.empty() ||
                                               area.levels.empty());
            });
        };
        std::string chosen = area.name;
        for (int k = 2; taken(chosen); ++k) chosen = area.name + " (" + std::to_string(k) + ")";
        new_names_.push_back({chosen, area.levels});
        if (chosen != area.name) {
            way.set_tag("name", chosen);
            out_.report.changes.push_back(input.name + ": way/" + std::to_string(way.id) + " name '" + area.name +
                                          "' → '" + chosen + "'");
        }
        return chosen;
    }

    ElementId fresh() { return next_fresh_--; }

    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
    const std::vector<MergeInput>& inputs_;
    MergeResult out_;
    ElementId next_fresh_ = -1;
    std::size_t input_index_ = 0;
    std::set<std::string> osmag_ids_, input_ids_, new_ids_;  // earlier inputs', this one's, chosen for it
    std::vector<std::pair<std::string, model::LevelSet>> names_, new_names_;
};

}  // namespace

namespace {

// The ways `keep` accepts, the nodes they use, every tagged node and every node no way
// uses; relations and comments as they are.
template <typename Keep>
io::Document piece_of(const io::Document& document, Keep keep) {
    io::Document out = document;
    out.ways.clear();
    out.nodes.clear();
    out.layout.clear();
    std::set<ElementId> used, used_anywhere;
    for (std::size_t w = 0; w < document.ways.size(); ++w) {
        const auto& way = document.ways[w];
        for (const auto id : way.nodes) used_anywhere.insert(id);
        if (!keep(w)) continue;
        out.ways.push_back(way);
        for (const auto id : way.nodes) used.insert(id);
    }
    for (const auto& node : document.nodes)
        if (used.count(node.id) || !node.tags.empty() || !used_anywhere.count(node.id)) out.nodes.push_back(node);
    out.reindex();
    return out;
}

}  // namespace

io::Document extract_level(const io::Document& document, double level) {
    return piece_of(document, [&](std::size_t w) {
        const auto text = document.ways[w].tag("level");
        const auto levels = text ? model::LevelSet::parse(*text) : std::nullopt;
        return !(text && levels && !levels->contains(level));
    });
}

std::pair<io::Document, io::Document> split_subtrees(const io::Document& document, const model::AreaGraph& graph,
                                                     const std::vector<model::AreaIndex>& tops) {
    std::set<std::size_t> inside;  // way indices of the subtrees' areas
    std::vector<model::AreaIndex> stack = tops;
    std::set<model::AreaIndex> seen;
    while (!stack.empty()) {
        const model::AreaIndex a = stack.back();
        stack.pop_back();
        if (!seen.insert(a).second) continue;
        inside.insert(graph.area(a).way);
        for (const auto child : graph.area(a).children) stack.push_back(child);
    }
    std::set<std::size_t> touching;  // passages with an end in the subtree
    for (const auto& p : graph.passages())
        if ((p.from.resolved() && inside.count(graph.area(p.from.target).way)) ||
            (p.to.resolved() && inside.count(graph.area(p.to.target).way)))
            touching.insert(p.way);
    return {piece_of(document, [&](std::size_t w) { return inside.count(w) || touching.count(w); }),
            piece_of(document, [&](std::size_t w) { return !inside.count(w); })};
}

MergeResult merge_documents(const std::vector<MergeInput>& inputs) {
    if (inputs.empty()) return {};
    return Combiner(inputs).run();
}

}  // namespace osmag::merge
