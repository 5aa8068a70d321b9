#include "osmag/io/writer.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "markup.hpp"
#include "osmag/io/atomic_file.hpp"
#include "osmag/io/xml_text.hpp"

namespace osmag::io {

namespace {

// What libxml2 would see between JOSM's elements: the default for TextIndex 0.
constexpr std::string_view top_level_indent = "\n  ";
constexpr std::string_view child_indent = "\n    ";
constexpr std::string_view element_closing_indent = "\n  ";
constexpr std::string_view root_closing_indent = "\n";

RawTagIndex raw_tag_of(const ChildSlot& slot) noexcept { return slot.raw; }
RawTagIndex raw_tag_of(const Document::Slot&) noexcept { return no_raw_tag; }  // kept in the element

/// Layout walk shared by the document and its elements. Slots are visited in order;
/// out-of-range and repeated slots are skipped; items that no slot lists are written
/// after the last slot of their kind or, without one, before the first slot of a kind
/// that comes later in JOSM's order (`rank`), or at the end.
template <std::size_t kinds, typename SlotType, typename Emit>
void walk_layout(const std::vector<SlotType>& layout, const std::array<std::size_t, kinds>& counts,
                 const std::array<int, kinds>& rank, Emit&& emit) {
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::array<std::vector<char>, kinds> written;
    for (std::size_t k = 0; k < kinds; ++k) written[k].assign(counts[k], 0);
    const auto valid = [&](const SlotType& slot) {
        const auto k = static_cast<std::size_t>(slot.kind);
        return k < kinds && slot.index < counts[k];
    };
    // Where the unlisted items of each kind go: before or after position `at`, or at the end.
    std::array<std::size_t, kinds> at;
    std::array<bool, kinds> after{};
    at.fill(none);
    for (std::size_t i = 0; i < layout.size(); ++i) {
        if (valid(layout[i])) {
            at[static_cast<std::size_t>(layout[i].kind)] = i;
            after[static_cast<std::size_t>(layout[i].kind)] = true;
        }
    }
    for (std::size_t k = 0; k < kinds; ++k) {
        if (at[k] != none) continue;
        for (std::size_t i = 0; i < layout.size(); ++i) {
            if (valid(layout[i]) && rank[static_cast<std::size_t>(layout[i].kind)] > rank[k]) {
                at[k] = i;
                break;
            }
        }
    }
    std::array<std::size_t, kinds> order;  // kinds by rank, for items placed at one point
    for (std::size_t k = 0; k < kinds; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
    const auto rest = [&](std::size_t k) {
        for (std::size_t j = 0; j < counts[k]; ++j) {
            if (!written[k][j]) {
                written[k][j] = 1;
                emit(k, j, default_text, no_raw_tag);
            }
        }
    };
    for (std::size_t i = 0; i < layout.size(); ++i) {
        for (const std::size_t k : order) {
            if (at[k] == i && !after[k]) rest(k);
        }
        const SlotType& slot = layout[i];
        if (valid(slot)) {
            const auto k = static_cast<std::size_t>(slot.kind);
            if (!written[k][slot.index]) {
                written[k][slot.index] = 1;
                emit(k, slot.index, slot.text, raw_tag_of(slot));
            }
        }
        for (const std::size_t k : order) {
            if (at[k] == i && after[k]) rest(k);
        }
    }
    for (const std::size_t k : order) {
        if (at[k] == none) rest(k);
    }
}

class Writer {
public:
    Writer(const Document& document, std::string& out) : doc_(document), out_(out) {}

    void document() {
        out_ += "<?xml version='1.0' encoding='UTF-8'?>\n";
        for (const Extra& extra : doc_.prolog) {
            verbatim(extra, nullptr);
            out_ += '\n';
        }
        const std::size_t mark = out_.size();
        markup::osm_start_tag(out_, doc_);
        finish_start_tag(mark, doc_.osm_start_tag, false);
        const std::array<std::size_t, 4> counts{doc_.nodes.size(), doc_.ways.size(), doc_.relations.size(),
                                                doc_.extras.size()};
        walk_layout(doc_.layout, counts, {0, 1, 2, 3}, [&](std::size_t kind, std::size_t index, TextIndex before, RawTagIndex) {
            text(before, top_level_indent);
            switch (static_cast<Document::Slot::Kind>(kind)) {
                case Document::Slot::Kind::node: element("node", doc_.nodes[index], nullptr, nullptr); break;
                case Document::Slot::Kind::way: element("way", doc_.ways[index], &doc_.ways[index], nullptr); break;
                case Document::Slot::Kind::relation:
                    element("relation", doc_.relations[index], nullptr, &doc_.relations[index]);
                    break;
                case Document::Slot::Kind::extra: verbatim(doc_.extras[index], nullptr); break;
            }
        });
        text(doc_.closing_text, root_closing_indent);
        out_ += "</osm>";
        if (doc_.epilog.empty()) {
            // After </osm> only markup and white space may follow, not a character
            // reference: the white space read there (a CR too) is written as it was.
            const std::string* trailing = doc_.text(doc_.trailing_text);
            if (!trailing) {
                out_ += '\n';
            } else if (trailing->find_first_not_of(" \t\r\n") == std::string::npos) {
                out_ += *trailing;
            } else {
                throw WriteError("cannot write the text after </osm> as XML: only white space may follow the root element");
            }
        } else {
            out_ += '\n';
            for (const Extra& extra : doc_.epilog) {
                verbatim(extra, nullptr);
                out_ += '\n';
            }
        }
    }

private:
    const Document& doc_;
    std::string& out_;

    [[noreturn]] static void unwritable(const std::string& what) {
        throw WriteError("cannot write " + what +
                         " as XML: it is not valid UTF-8 or holds a control character that XML 1.0 cannot represent");
    }

    void text(TextIndex index, std::string_view usual) {
        const std::string* stored = doc_.text(index);
        if (!stored) {
            out_ += usual;
        } else if (!append_escaped_text(out_, *stored)) {
            unwritable("the text between elements");
        }
    }

    /// Ends a start tag that began at `mark`: swaps in the start tag as read while the
    /// element still renders the same, then closes it ('>' or, when `empty`, '/>').
    void finish_start_tag(std::size_t mark, RawTagIndex raw, bool empty) {
        if (raw != no_raw_tag && raw <= doc_.raw_tags.size()) {
            const RawStartTag& original = doc_.raw_tags[raw - 1];
            if (markup::fingerprint(std::string_view(out_).substr(mark)) == original.fingerprint) {
                out_.resize(mark);
                out_ += original.text;  // it holds its own spacing before the end
                out_ += empty ? "/>" : ">";
                return;
            }
        }
        out_ += empty ? " />" : ">";
    }

    template <typename Start>
    void child(Start&& start_tag, RawTagIndex raw) {
        const std::size_t mark = out_.size();
        start_tag();
        finish_start_tag(mark, raw, true);
    }

    void element(const char* name, const Element& e, const Way* way, const Relation* relation) {
        const ElementRef owner{way ? ElementType::way : relation ? ElementType::relation : ElementType::node, e.id};
        const std::size_t mark = out_.size();
        if (way) markup::start_tag(out_, *way);
        else if (relation) markup::start_tag(out_, *relation);
        else markup::start_tag(out_, static_cast<const Node&>(e));
        const std::size_t nds = way ? way->nodes.size() : 0;
        const std::size_t members = relation ? relation->members.size() : 0;
        const bool empty = nds + members + e.tags.size() + e.extras.size() == 0;
        if (empty && e.closing_text == default_text) {
            finish_start_tag(mark, e.raw_start_tag, true);
            return;
        }
        finish_start_tag(mark, e.raw_start_tag, false);
        if (!empty) {
            // ChildSlot kinds: nd, tag, member, extra; JOSM order: nd/member, tag, extra.
            const std::array<std::size_t, 4> counts{nds, e.tags.size(), members, e.extras.size()};
            walk_layout(e.layout, counts, {0, 1, 0, 2},
                        [&](std::size_t kind, std::size_t index, TextIndex before, RawTagIndex raw) {
                text(before, child_indent);
                switch (static_cast<ChildSlot::Kind>(kind)) {
                    case ChildSlot::Kind::nd:
                        child([&] { markup::nd_start_tag(out_, way->nodes[index]); }, raw);
                        break;
                    case ChildSlot::Kind::tag:
                        child([&] { markup::start_tag(out_, e.tags[index], owner); }, raw);
                        break;
                    case ChildSlot::Kind::member:
                        child([&] { markup::start_tag(out_, relation->members[index], owner); }, raw);
                        break;
                    case ChildSlot::Kind::extra: verbatim(e.extras[index], &owner); break;
                }
            });
        }
        text(e.closing_text, element_closing_indent);
        out_ += "</";
        out_ += name;
        out_ += '>';
    }

    /// `owner`: the element it is in, or nullptr for the top level.
    void verbatim(const Extra& extra, const ElementRef* owner) {
        if (extra.kind == Extra::Kind::element) {
            out_ += extra.text;
            return;
        }
        if (!valid_comment_text(extra.text))
            throw WriteError("cannot write the comment " + (owner ? "in " + owner->str() : std::string("at the top level")) +
                             " as XML: it holds \"--\", ends with '-', or is not valid text");
        out_ += "<!--";
        out_ += extra.text;
        out_ += "-->";
    }
};

}  // namespace

std::string write_string(const Document& document) {
    std::string out;
    // JOSM files are about 150 bytes per node; reserving avoids most regrowth.
    out.reserve(200 + 160 * document.nodes.size() + 300 * document.ways.size() + 300 * document.relations.size());
    Writer(document, out).document();
    return out;
}

void write_stream(const Document& document, std::ostream& out) {
    const std::string text = write_string(document);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw WriteError("cannot write the OSM XML to the output stream");
}

void write_file(const Document& document, const std::string& path, const WriteOptions& options) {
    // Serialise first: a document that cannot be written never touches the disk.
    write_text_file_atomically(write_string(document), path, options);
}

void write_text_file_atomically(const std::string& content, const std::string& path, const WriteOptions& options) {
    AtomicFile file(path, options);
    file.write(content);
    file.commit();
}

}  // namespace osmag::io
