// Internal to osmag_io: the start tag being reported, as written in the file. The writer
// writes most start tags exactly as JOSM does, so the reader keeps a tag's text
// (Document::raw_tags, see RawStartTag) only when it differs from what the writer would
// make of the element: a byte scan tells the usual case apart without rendering.
#pragma once

#include <libxml/parser.h>

#include <string>
#include <string_view>
#include <vector>

#include "markup.hpp"
#include "osmag/io/document.hpp"
#include "osmag/io/writer.hpp"
#include "sax_attributes.hpp"

namespace osmag::io {

class StartTagScanner {
public:
    /// Finds the start tag being reported in libxml2's buffer: at the start callback the
    /// input stands on its closing '>' or "/>", and the tag (which holds no '<') is still
    /// in the buffer, since libxml2 keeps what precedes its position when it shrinks.
    /// Not found when the tag stops at a byte XML forbids (libxml2 reports the element,
    /// then fails): what follows then sees no text, never an earlier tag's.
    void locate(const xmlParserInput* input) noexcept;

    bool found() const noexcept { return found_; }
    /// From '<' up to, not including, '>' or "/>"; valid while found().
    std::string_view text() const noexcept { return text_; }
    bool empty_form() const noexcept { return empty_form_; }  ///< "/>"

    /// Whether the start tag as written is "<name", then " name='value'" for each attribute
    /// in order with its value exactly as in the file (libxml2 passed a pointer into its
    /// buffer: plain ASCII without '&', '<' or '\'') and free of '"' and '>', then nothing
    /// before '>' or one space before "/>". Such a tag is what the writer writes of the
    /// attributes; a false answer only means "render and compare". False when !found().
    bool plain(const xmlChar* localname, const sax::Attributes& attributes) const noexcept;

    /// Keeps the start tag as written in `raw_tags` when it differs from what the writer
    /// makes of the element (`render` appends that), which is rare; returns its index or
    /// no_raw_tag. `usual`: what plain() and the kind's own checks say (true: nothing to keep).
    template <typename Render>
    RawTagIndex keep_if_unusual(bool usual, std::vector<RawStartTag>& raw_tags, Render&& render) {
        if (!found_ || usual) return no_raw_tag;
        scratch_.clear();
        try {
            render(scratch_);
        } catch (const WriteError&) {
            return no_raw_tag;  // not reachable with what libxml2 accepts; never fatal here
        }
        if (text_.size() >= scratch_.size() && text_.compare(0, scratch_.size(), scratch_) == 0 &&
            text_.substr(scratch_.size()) == (empty_form_ ? " " : ""))
            return no_raw_tag;
        raw_tags.push_back({std::string(text_), markup::fingerprint(scratch_)});
        return static_cast<RawTagIndex>(raw_tags.size());
    }

private:
    std::string_view text_;
    bool found_ = false;
    bool empty_form_ = false;
    std::string scratch_;  ///< what the writer makes of the element
};

}  // namespace osmag::io
