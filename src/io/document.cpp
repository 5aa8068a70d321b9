#include "osmag/io/document.hpp"

#include <algorithm>

namespace osmag::io {

const char* to_string(ElementType type) noexcept {
    switch (type) {
        case ElementType::node: return "node";
        case ElementType::way: return "way";
        case ElementType::relation: return "relation";
    }
    return "node";
}

std::string ElementRef::str() const { return std::string(to_string(type)) + '/' + std::to_string(id); }

void Element::set_tag(std::string_view key, std::string_view value) {
    if (const auto i = tags.position(key)) return tags.set_value(*i, value);
    tags.push_back({key, value});
}

bool Element::remove_tag(std::string_view key) {
    const auto position = tags.position(key);
    if (!position) return false;
    const auto removed = static_cast<std::uint32_t>(*position);
    tags.erase(*position);
    // Keep the layout pointing at the same tags: drop the removed tag's slot, shift the rest.
    layout.erase(std::remove_if(layout.begin(), layout.end(),
                                [removed](const ChildSlot& s) {
                                    return s.kind == ChildSlot::Kind::tag && s.index == removed;
                                }),
                 layout.end());
    for (auto& slot : layout) {
        if (slot.kind == ChildSlot::Kind::tag && slot.index > removed) --slot.index;
    }
    return true;
}

const std::string* Element::attribute(std::string_view name) const noexcept {
    for (const auto& a : attributes) {
        if (a.name == name) return &a.value;
    }
    return nullptr;
}

bool Element::deleted() const noexcept {
    const std::string* action = attribute("action");
    return action && *action == "delete";
}

const std::string* Document::text(TextIndex index) const noexcept {
    if (index == default_text || index > texts.size()) return nullptr;
    return &texts[index - 1];
}

TextIndex Document::add_text(std::string_view text) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
        if (texts[i] == text) return static_cast<TextIndex>(i + 1);
    }
    texts.emplace_back(text);
    return static_cast<TextIndex>(texts.size());
}

namespace {

template <typename Elements>
void index_first(const Elements& elements, std::unordered_map<ElementId, std::size_t>& index) {
    index.clear();
    index.reserve(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) index.emplace(elements[i].id, i);  // keeps the first
}

template <typename Map>
std::optional<std::size_t> lookup(const Map& index, ElementId id) noexcept {
    const auto it = index.find(id);
    if (it == index.end()) return std::nullopt;
    return it->second;
}

}  // namespace

void Document::reindex() {
    index_first(nodes, node_index_);
    index_first(ways, way_index_);
    index_first(relations, relation_index_);
    if (next_fresh_id_ != 0) {
        for (const auto& n : nodes) note_id(n.id);
        for (const auto& w : ways) note_id(w.id);
        for (const auto& r : relations) note_id(r.id);
    }
}

const Node* Document::find_node(ElementId id) const noexcept {
    const auto i = lookup(node_index_, id);
    return i && *i < nodes.size() ? &nodes[*i] : nullptr;
}

const Way* Document::find_way(ElementId id) const noexcept {
    const auto i = lookup(way_index_, id);
    return i && *i < ways.size() ? &ways[*i] : nullptr;
}

const Relation* Document::find_relation(ElementId id) const noexcept {
    const auto i = lookup(relation_index_, id);
    return i && *i < relations.size() ? &relations[*i] : nullptr;
}

std::optional<std::size_t> Document::node_index(ElementId id) const noexcept { return lookup(node_index_, id); }

std::optional<std::size_t> Document::way_index(ElementId id) const noexcept { return lookup(way_index_, id); }

std::size_t Document::add_node(Node node) {
    note_id(node.id);
    nodes.push_back(std::move(node));
    node_index_.emplace(nodes.back().id, nodes.size() - 1);
    return nodes.size() - 1;
}

std::size_t Document::add_way(Way way) {
    note_id(way.id);
    ways.push_back(std::move(way));
    way_index_.emplace(ways.back().id, ways.size() - 1);
    return ways.size() - 1;
}

std::size_t Document::add_relation(Relation relation) {
    note_id(relation.id);
    relations.push_back(std::move(relation));
    relation_index_.emplace(relations.back().id, relations.size() - 1);
    return relations.size() - 1;
}

void Document::note_id(ElementId id) noexcept {
    // Only tracked once fresh_id() has computed the minimum; before that it scans.
    if (next_fresh_id_ != 0 && id <= next_fresh_id_) next_fresh_id_ = id - 1;
}

ElementId Document::fresh_id() {
    if (next_fresh_id_ == 0) {
        ElementId lowest = 0;
        for (const auto& n : nodes) lowest = std::min(lowest, n.id);
        for (const auto& w : ways) lowest = std::min(lowest, w.id);
        for (const auto& r : relations) lowest = std::min(lowest, r.id);
        next_fresh_id_ = lowest - 1;
    }
    return next_fresh_id_--;
}

namespace {

template <class Elements>
void drop_layout_of(Elements& elements) {
    for (auto& e : elements) {
        std::vector<Attribute>().swap(e.attributes);
        std::vector<ChildSlot>().swap(e.layout);
        std::vector<Extra>().swap(e.extras);
        e.closing_text = default_text;
        e.raw_start_tag = no_raw_tag;
    }
}

}  // namespace

void Document::drop_source_layout() {
    drop_layout_of(nodes);
    drop_layout_of(ways);
    drop_layout_of(relations);
    decltype(layout)().swap(layout);
    decltype(texts)().swap(texts);
    decltype(raw_tags)().swap(raw_tags);
}

}  // namespace osmag::io
