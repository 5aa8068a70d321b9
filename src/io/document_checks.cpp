#include "document_checks.hpp"

#include <unordered_set>
#include <vector>

namespace osmag::io {

namespace {

std::string ref(ElementType type, ElementId id) { return ElementRef{type, id}.str(); }

bool same_members(const Relation& a, const Relation& b) {
    if (a.members.size() != b.members.size()) return false;
    for (std::size_t m = 0; m < a.members.size(); ++m) {
        const Member &x = a.members[m], &y = b.members[m];
        if (x.type != y.type || x.ref != y.ref || x.role != y.role) return false;
    }
    return true;
}

class DocumentChecks {
public:
    DocumentChecks(Document& document, const std::string& file, Diagnostics& diagnostics)
        : doc_(document), file_(file), diagnostics_(diagnostics) {}

    void run() {
        doc_.reindex();
        check_duplicates();
        check_way_nodes();
    }

private:
    void check_duplicates() {
        for (const Node& node : doc_.nodes) {
            const Node& first = *doc_.find_node(node.id);
            if (&first == &node) continue;
            const bool same = first.valid_coordinates == node.valid_coordinates &&
                              (!node.valid_coordinates || (first.lat == node.lat && first.lon == node.lon));
            duplicate(ElementType::node, first, node, same, same ? "the same coordinates" : "different coordinates");
        }
        for (const Way& way : doc_.ways) {
            const Way& first = *doc_.find_way(way.id);
            if (&first == &way) continue;
            const bool same = first.nodes == way.nodes && first.tags == way.tags;
            duplicate(ElementType::way, first, way, same, same ? "the same nodes and tags" : "different nodes or tags");
        }
        for (const Relation& relation : doc_.relations) {
            const Relation& first = *doc_.find_relation(relation.id);
            if (&first == &relation) continue;
            const bool same = first.tags == relation.tags && same_members(first, relation);
            duplicate(ElementType::relation, first, relation, same,
                      same ? "the same members and tags" : "different members or tags");
        }
    }

    void check_way_nodes() {
        std::unordered_set<ElementId> reported;
        for (const Way& way : doc_.ways) {
            if (way.nodes.size() < 2) {
                diagnostics_.add(Diagnostic::error("osm.way_too_short",
                                                   "way " + std::to_string(way.id) + " has " +
                                                       std::to_string(way.nodes.size()) +
                                                       (way.nodes.size() == 1 ? " node" : " nodes") +
                                                       "; a way needs at least 2")
                                     .about(ref(ElementType::way, way.id))
                                     .in(file_, way.line));
            }
            reported.clear();
            for (const ElementId node : way.nodes) {
                if (doc_.find_node(node) || !reported.insert(node).second) continue;
                diagnostics_.add(Diagnostic::error("osm.missing_node", "way " + std::to_string(way.id) +
                                                                           " refers to node " + std::to_string(node) +
                                                                           ", which is not in the file")
                                     .about({ref(ElementType::way, way.id), ref(ElementType::node, node)})
                                     .in(file_, way.line));
            }
        }
    }

    void duplicate(ElementType type, const Element& first, const Element& again, bool same, const char* how) {
        diagnostics_.add(Diagnostic::make(same ? Severity::warning : Severity::error, "osm.duplicate_id",
                                          std::string(to_string(type)) + ' ' + std::to_string(again.id) +
                                              " appears twice (lines " + std::to_string(first.line) + " and " +
                                              std::to_string(again.line) + ") with " + how +
                                              "; the first one is used")
                             .about(ref(type, again.id))
                             .in(file_, again.line));
    }

    Document& doc_;
    const std::string& file_;
    Diagnostics& diagnostics_;
};

}  // namespace

void check_document(Document& document, const std::string& file, Diagnostics& diagnostics) {
    DocumentChecks(document, file, diagnostics).run();
}

}  // namespace osmag::io
