// OSM XML → Document with libxml2's SAX2 push parser. Only the SAX2 element, text,
// comment and processing-instruction callbacks are set, so libxml2 builds no tree; every
// DTD callback refuses the file, so no entity is ever declared, expanded or loaded.
#include "osmag/io/reader.hpp"

#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/SAX2.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "markup.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/io/xml_text.hpp"

namespace osmag::io {

namespace {

std::string format_read_error(const std::string& file, int line, const std::string& message) {
    std::string text = file;
    if (line > 0) text += ':' + std::to_string(line);
    return text + ": " + message;
}

}  // namespace

ReadError::ReadError(std::string file, int line, std::string message)
    : std::runtime_error(format_read_error(file, line, message)),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(message)) {}

namespace {

constexpr std::size_t chunk_size = 64 * 1024;

// The text libxml2 writes between JOSM's elements.
constexpr std::string_view top_level_indent = "\n  ";
constexpr std::string_view child_indent = "\n    ";
constexpr std::string_view element_closing_indent = "\n  ";
constexpr std::string_view root_closing_indent = "\n";

const char* chars(const xmlChar* text) noexcept { return reinterpret_cast<const char*>(text); }

bool parse_integer(std::string_view text, ElementId& value) noexcept {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && !text.empty();
}

enum class NumberProblem { none, missing, not_a_number, not_finite, out_of_range };

NumberProblem parse_coordinate(const std::string* text, double limit, double& value) noexcept {
    if (!text) return NumberProblem::missing;
    const char* begin = text->data();
    const char* end = begin + text->size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (text->empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return NumberProblem::not_a_number;
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) return NumberProblem::not_finite;
    if (value < -limit || value > limit) return NumberProblem::out_of_range;
    return NumberProblem::none;
}

/// Whether text[0, size) holds '"' or '>', eight bytes at a time.
bool has_quote_or_greater(const char* text, std::size_t size) noexcept {
    constexpr std::uint64_t ones = 0x0101010101010101ull, highs = 0x8080808080808080ull;
    const auto has_byte = [](std::uint64_t word, std::uint64_t pattern) {
        const std::uint64_t x = word ^ pattern;
        return ((x - ones) & ~x & highs) != 0;
    };
    const auto word_has = [&](std::size_t at) {
        std::uint64_t word;
        std::memcpy(&word, text + at, 8);
        return has_byte(word, ones * '"') || has_byte(word, ones * '>');
    };
    if (size < 8) {
        for (std::size_t i = 0; i < size; ++i) {
            if (text[i] == '"' || text[i] == '>') return true;
        }
        return false;
    }
    for (std::size_t i = 0; i + 8 < size; i += 8) {
        if (word_has(i)) return true;
    }
    return word_has(size - 8);  // the last eight bytes, overlapping the loop's
}

/// Whether `text`, an integer that parsed, is written as the writer writes it (no '+',
/// no leading zeros, no "-0").
bool canonical_integer(std::string_view text) noexcept {
    if (text == "0") return true;
    const std::size_t digits = text[0] == '-' ? 1 : 0;
    return text.size() > digits && text[digits] != '0';
}

bool is_whitespace(std::string_view text) noexcept {
    return std::all_of(text.begin(), text.end(),
                       [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; });
}

/// An attribute value as SAX2 hands it over, decoded. Without XML_PARSE_NOENT libxml2
/// passes "&amp;" (and "&#38;") on as the five characters "&#38;", for its tree builder
/// to re-parse; no other '&' can be left in a value, so that is the only fix needed.
void assign_attribute_value(std::string& value, const xmlChar* begin, const xmlChar* end) {
    const std::string_view raw(chars(begin), static_cast<std::size_t>(end - begin));
    if (std::memchr(raw.data(), '&', raw.size()) == nullptr) {
        value.assign(raw.data(), raw.size());
        return;
    }
    value.clear();
    value.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw.compare(i, 5, "&#38;") == 0) {
            value += '&';
            i += 4;
        } else {
            value += raw[i];
        }
    }
}

std::string attribute_value(const xmlChar* begin, const xmlChar* end) {
    std::string value;
    assign_attribute_value(value, begin, end);
    return value;
}

std::string qualified_name(const xmlChar* localname, const xmlChar* prefix) {
    std::string name;
    if (prefix) {
        name += chars(prefix);
        name += ':';
    }
    name += chars(localname);
    return name;
}

std::string trimmed(const char* message) {
    std::string text = message ? message : "unknown error";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    // A ReadError is one line ("file:line: problem"); libxml2 puts details on a second.
    for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
        text.replace(at, 1, "; ");
    return text;
}

/// libxml2's "Input is not proper UTF-8, indicate encoding !; Bytes: 0xE9 0x20" in words a
/// map author can act on; other messages unchanged.
std::string explained(const std::string& message) {
    if (message.rfind("Input is not proper UTF-8", 0) != 0) return message;
    const auto bytes = message.find("Bytes: ");
    return "the text is not valid UTF-8" +
           (bytes == std::string::npos ? std::string() : " (" + message.substr(bytes) + ")") +
           "; save the file as UTF-8, or name its encoding in <?xml version='1.0' encoding='...'?>";
}

std::string describe(NumberProblem problem, const char* name, const std::string* text, const char* range) {
    switch (problem) {
        case NumberProblem::missing: return std::string("has no ") + name + " attribute";
        case NumberProblem::not_a_number: return std::string("has ") + name + "='" + *text + "', which is not a number";
        case NumberProblem::not_finite: return std::string("has ") + name + "='" + *text + "', which is not a finite number";
        case NumberProblem::out_of_range:
            return std::string("has ") + name + "='" + *text + "', outside " + range;
        case NumberProblem::none: break;
    }
    return {};
}

std::string ref(ElementType type, ElementId id) { return ElementRef{type, id}.str(); }

/// SAX2 state. libxml2 is C: no exception may leave a callback, so each one catches and
/// stops the parser; the exception is rethrown once xmlParseChunk has returned.
class Parser {
public:
    Parser(std::string source_name, ReadResult& result) : source_(std::move(source_name)), result_(result) {
        result_.document.source_name = source_;
    }
    ~Parser() {
        if (ctxt_) xmlFreeParserCtxt(ctxt_);
        if (generic_installed_) xmlSetGenericErrorFunc(saved_generic_context_, saved_generic_);
    }
    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;

    /// Reserves room for a file of about `bytes` (JOSM files: ~180 bytes per node).
    void expect_size(std::size_t bytes) {
        result_.document.nodes.reserve(bytes / 200 + 16);
        result_.document.ways.reserve(bytes / 1500 + 4);
    }

    /// Parses the next piece of the file; throws ReadError once parsing has failed.
    void feed(const char* data, std::size_t size) {
        total_ += size;
        // The last bytes: what follows </osm> is not reported by libxml2.
        tail_.append(data + (size > 64 ? size - 64 : 0), std::min<std::size_t>(size, 64));
        if (tail_.size() > 128) tail_.erase(0, tail_.size() - 64);
        if (!ctxt_) {
            // The first bytes go to the constructor for encoding detection.
            const std::size_t head = std::min<std::size_t>(size, 4);
            create(data, head);
            data += head;
            size -= head;
        }
        while (size > 0 && !stopped()) {
            const int piece = static_cast<int>(std::min<std::size_t>(size, chunk_size));
            xmlParseChunk(ctxt_, data, piece, 0);
            data += piece;
            size -= static_cast<std::size_t>(piece);
        }
        check();
    }

    void finish() {
        if (total_ == 0) throw ReadError(source_, 0, "the file is empty (expected OSM XML)");
        if (!stopped()) {
            xmlParseChunk(ctxt_, nullptr, 0, 1);
            // libxml2 only sees the end of input now; its messages for a cut file ("Extra
            // content at the end of the document") mislead, so say what happened.
            if (fatal_ && !root_closed_) {
                const std::string what = root_seen_ ? "truncated: the file ends before </osm>"
                                                    : "not OSM XML: the file ends before an <osm> element was read";
                const bool generic = fatal_->problem() == "malformed XML: Extra content at the end of the document";
                fatal_.emplace(source_, fatal_->line(), generic ? what : what + " (" + fatal_->problem() + ")");
            }
        }
        check();
        if (!root_seen_ || !root_closed_)
            throw ReadError(source_, line(), "truncated or incomplete XML: the <osm> element is not closed");
        Document& doc = result_.document;
        if (ctxt_->version) doc.xml_version = chars(ctxt_->version);
        if (ctxt_->encoding) doc.encoding = chars(ctxt_->encoding);
        check_references();
        const std::size_t last_markup = tail_.rfind('>');
        if (doc.epilog.empty() && last_markup != std::string::npos) {
            const std::string_view after = std::string_view(tail_).substr(last_markup + 1);
            if (after != "\n" && is_whitespace(after)) doc.trailing_text = doc.add_text(after);
        }
    }

private:
    enum class Open { none, node, way, relation };
    enum class CaptureTarget { top_level, child, discard };

    std::string source_;
    ReadResult& result_;
    xmlParserCtxtPtr ctxt_ = nullptr;
    std::size_t total_ = 0;
    std::string tail_;  // the last 64 to 128 bytes of input
    std::optional<ReadError> fatal_;
    std::string generic_text_;  // libxml2's generic error messages (see on_generic_error)
    xmlGenericErrorFunc saved_generic_ = nullptr;
    void* saved_generic_context_ = nullptr;
    bool generic_installed_ = false;
    std::exception_ptr exception_;

    static constexpr int max_element_depth = 256;  // libxml2's own limit for trees
    int depth_ = 0;  // open elements
    bool root_seen_ = false, root_closed_ = false;
    Open open_ = Open::none;      // element at depth 2, at the end of its vector
    bool child_open_ = false;     // an nd / tag / member (depth 3) is open
    bool child_content_reported_ = false;
    std::string pending_text_;    // character data since the last markup at depth 1 or 2
    std::string scratch_, number_;

    // The start tag being reported, as in the file (see RawStartTag).
    std::string_view raw_;        // from '<' up to, not including, '>' or "/>"
    bool raw_found_ = false;
    bool raw_empty_form_ = false; // "/>"

    std::unordered_map<std::string, TextIndex> text_index_;

    // Verbatim capture of an element (unknown, bounds, or with a bad id).
    int capture_depth_ = 0;  // depth of the captured element while capturing, else 0
    bool capture_tag_open_ = false;
    bool capture_tag_raw_ = false;  // the open tag was copied as written
    std::string capture_;
    int capture_line_ = 0;
    TextIndex capture_text_ = default_text;
    CaptureTarget capture_target_ = CaptureTarget::discard;

    // Names interned in libxml2's dictionary: SAX2 passes names from it, so pointers compare.
    struct Names {
        const xmlChar *osm, *node, *way, *relation, *bounds, *tag, *nd, *member, *id, *k, *v, *ref, *type, *role;
    } names_{};

    const xmlChar* intern(const char* name) {
        const xmlChar* interned = xmlDictLookup(ctxt_->dict, reinterpret_cast<const xmlChar*>(name), -1);
        if (!interned) throw std::bad_alloc();
        return interned;
    }

    bool stopped() const noexcept { return fatal_ || exception_ || ctxt_->instate == XML_PARSER_EOF; }

    void check() {
        if (exception_) std::rethrow_exception(exception_);
        // A byte sequence the declared encoding cannot decode stops libxml2 through its
        // generic error channel only ("input conversion failed … bytes 0xFF 0xFF …"); what
        // follows from it (a cut attribute, an unclosed <osm>) would mislead.
        const auto conversion = generic_text_.find("input conversion failed");
        if (conversion != std::string::npos) {
            const auto bytes = generic_text_.find("bytes ", conversion);
            const auto end = bytes == std::string::npos ? bytes : generic_text_.find('\n', bytes);
            const std::string encoding = ctxt_ && ctxt_->encoding ? chars(ctxt_->encoding) : "the declared encoding";
            throw ReadError(source_, fatal_ ? fatal_->line() : line(),
                            "malformed XML: the text is not valid " + encoding +
                                (bytes == std::string::npos ? std::string()
                                                            : " (" + generic_text_.substr(bytes, end - bytes) + ")") +
                                ", the encoding the file declares; save it as UTF-8, or declare the encoding it is in");
        }
        if (fatal_) throw *fatal_;
    }

    int line() const noexcept { return ctxt_ ? xmlSAX2GetLineNumber(ctxt_) : 0; }

    void fail(std::string message, int at_line = -1) {
        if (!fatal_) fatal_.emplace(source_, at_line < 0 ? line() : at_line, std::move(message));
        xmlStopParser(ctxt_);
    }

    void add(std::string code, Severity severity, std::string message, std::vector<std::string> elements,
             int at_line) {
        Diagnostic d;
        d.code = std::move(code);
        d.severity = severity;
        d.message = std::move(message);
        d.elements = std::move(elements);
        d.file = source_;
        d.line = at_line;
        result_.diagnostics.add(std::move(d));
    }

    TextIndex take_text(std::string_view usual) {
        TextIndex index = default_text;
        if (pending_text_ != usual) {
            const auto [it, inserted] = text_index_.try_emplace(pending_text_, default_text);
            if (inserted) {
                result_.document.texts.push_back(pending_text_);
                it->second = static_cast<TextIndex>(result_.document.texts.size());
            }
            index = it->second;
        }
        pending_text_.clear();
        return index;
    }

    Element& open_element() {
        Document& doc = result_.document;
        switch (open_) {
            case Open::way: return doc.ways.back();
            case Open::relation: return doc.relations.back();
            default: return doc.nodes.back();
        }
    }

    // --- libxml2 setup -------------------------------------------------------------------

    void create(const char* head, std::size_t size) {
        static const bool initialised = (xmlInitParser(), true);
        (void)initialised;
        xmlSAXHandler sax;
        std::memset(&sax, 0, sizeof sax);
        sax.initialized = XML_SAX2_MAGIC;
        sax.startElementNs = &Parser::on_start;
        sax.endElementNs = &Parser::on_end;
        sax.characters = &Parser::on_characters;
        sax.ignorableWhitespace = &Parser::on_characters;
        sax.comment = &Parser::on_comment;
        sax.processingInstruction = &Parser::on_processing_instruction;
        sax.serror = &Parser::on_error;
        // Everything a DTD could bring in is refused or answered with "nothing".
        sax.internalSubset = &Parser::on_doctype;
        sax.externalSubset = &Parser::on_doctype;
        sax.entityDecl = &Parser::on_entity_declaration;
        sax.unparsedEntityDecl = &Parser::on_unparsed_entity_declaration;
        sax.getEntity = &Parser::no_entity;
        sax.getParameterEntity = &Parser::no_entity;
        sax.resolveEntity = &Parser::no_input;
        // libxml2 prints messages without a parser context through its (per-thread)
        // generic error handler: captured while this parser lives, restored afterwards.
        saved_generic_ = xmlGenericError;
        saved_generic_context_ = xmlGenericErrorContext;
        xmlSetGenericErrorFunc(this, &Parser::on_generic_error);
        generic_installed_ = true;
        ctxt_ = xmlCreatePushParserCtxt(&sax, this, head, static_cast<int>(size), source_.c_str());
        if (!ctxt_) throw std::bad_alloc();
        // No XML_PARSE_NOENT, DTDLOAD, DTDATTR or HUGE: entities stay unexpanded, no DTD is
        // read, and libxml2's size limits (10 MB per text or attribute value) hold.
        xmlCtxtUseOptions(ctxt_, XML_PARSE_NONET | XML_PARSE_NOCDATA);
        names_ = {intern("osm"), intern("node"),   intern("way"), intern("relation"), intern("bounds"),
                  intern("tag"), intern("nd"),     intern("member"), intern("id"),     intern("k"),
                  intern("v"),   intern("ref"),    intern("type"), intern("role")};
        check();
    }

    template <typename Body>
    static void guarded(void* user, Body&& body) noexcept {
        auto* self = static_cast<Parser*>(user);
        if (self->fatal_ || self->exception_) return;
        try {
            body(*self);
        } catch (...) {
            self->exception_ = std::current_exception();
            xmlStopParser(self->ctxt_);
        }
    }

    /// libxml2's untyped messages (encoding conversion, I/O) would go to stderr: kept here.
    static void on_generic_error(void* user, const char* format, ...) {
        auto* self = static_cast<Parser*>(user);
        if (!self || self->generic_text_.size() > 1024) return;
        char text[512];
        va_list arguments;
        va_start(arguments, format);
        std::vsnprintf(text, sizeof text, format, arguments);
        va_end(arguments);
        try {
            self->generic_text_ += text;
        } catch (...) {
        }
    }

    static void on_error(void* user, xmlErrorPtr error) {
        auto* self = static_cast<Parser*>(user);
        if (!error || error->level == XML_ERR_WARNING || self->fatal_) return;
        try {
            const std::string message = trimmed(error->message);
            const bool limit = message.find("Huge input lookup") != std::string::npos ||
                               message.find("too long") != std::string::npos ||
                               message.find("huge") != std::string::npos;
            self->fatal_.emplace(self->source_, error->line,
                                 limit ? "too large: a name, start tag, value or text exceeds libxml2's size limits (" +
                                             message + ")"
                                       : "malformed XML: " + explained(message));
        } catch (...) {
            self->exception_ = std::current_exception();
        }
        // No xmlStopParser here: libxml2 is inside its own error path and halts by itself
        // on fatal errors; feed() stops at the next chunk.
    }

    static void on_doctype(void* user, const xmlChar*, const xmlChar*, const xmlChar*) {
        guarded(user, [](Parser& self) {
            self.fail("DOCTYPE is not allowed in OSM files (a DTD can declare entities that expand "
                      "without bound or read other files); remove the <!DOCTYPE ...> declaration");
        });
    }

    static void on_entity_declaration(void* user, const xmlChar*, int, const xmlChar*, const xmlChar*, xmlChar*) {
        guarded(user, [](Parser& self) { self.fail("entity declarations are not allowed in OSM files"); });
    }

    static void on_unparsed_entity_declaration(void* user, const xmlChar*, const xmlChar*, const xmlChar*,
                                               const xmlChar*) {
        guarded(user, [](Parser& self) { self.fail("entity declarations are not allowed in OSM files"); });
    }

    static xmlEntityPtr no_entity(void*, const xmlChar*) { return nullptr; }
    static xmlParserInputPtr no_input(void*, const xmlChar*, const xmlChar*) { return nullptr; }

    // --- SAX2 callbacks --------------------------------------------------------------------

    static void on_start(void* user, const xmlChar* localname, const xmlChar* prefix, const xmlChar*,
                         int nb_namespaces, const xmlChar** namespaces, int nb_attributes, int,
                         const xmlChar** attributes) {
        guarded(user, [&](Parser& self) {
            self.start(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
        });
    }

    static void on_end(void* user, const xmlChar* localname, const xmlChar* prefix, const xmlChar*) {
        guarded(user, [&](Parser& self) { self.end(localname, prefix); });
    }

    static void on_characters(void* user, const xmlChar* text, int length) {
        guarded(user, [&](Parser& self) { self.characters(std::string_view(chars(text), static_cast<std::size_t>(length))); });
    }

    static void on_comment(void* user, const xmlChar* text) {
        guarded(user, [&](Parser& self) { self.comment(chars(text)); });
    }

    static void on_processing_instruction(void* user, const xmlChar* target, const xmlChar* data) {
        guarded(user, [&](Parser& self) {
            std::string text = "<?";
            text += chars(target);
            if (data && *data) {
                text += ' ';
                text += chars(data);
            }
            text += "?>";
            self.verbatim(Extra::Kind::element, std::move(text), self.line());
        });
    }

    // --- elements ------------------------------------------------------------------------

    void start(const xmlChar* localname, const xmlChar* prefix, int nb_namespaces, const xmlChar** namespaces,
               int nb_attributes, const xmlChar** attributes) {
        const int at_line = line();
        // OSM XML nests 3 levels (osm > node > tag); libxml2's SAX mode has no depth limit,
        // and each level costs memory in its stacks: a 100 MB file of "<a>" would take GBs.
        if (depth_ >= max_element_depth) {
            fail("too deep: elements are nested more than " + std::to_string(max_element_depth) +
                     " levels (OSM XML needs 3); this is not an OSM file or it is damaged",
                 at_line);
            return;
        }
        locate_start_tag();
        if (capture_depth_) {
            capture_start_tag(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
            ++depth_;
            return;
        }
        if (depth_ == 0) {
            start_root(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes, at_line);
        } else if (depth_ == 1) {
            start_top_level(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes, at_line);
        } else if (depth_ == 2) {
            start_child(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes, at_line);
        } else {
            // An element inside an nd, tag or member: OSM has none, so it is dropped.
            add("osm.unexpected_content", Severity::warning,
                "element <" + qualified_name(localname, prefix) + "> inside an nd, tag or member element is not "
                "OSM data and is dropped",
                {open_element_ref()}, at_line);
            begin_capture(CaptureTarget::discard, default_text, at_line);
            capture_start_tag(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
        }
        ++depth_;
    }

    void end(const xmlChar* localname, const xmlChar* prefix) {
        if (capture_depth_) {
            if (capture_tag_open_) {
                capture_ += capture_tag_raw_ ? "/>" : " />";
                capture_tag_open_ = false;
            } else {
                capture_ += "</";
                capture_ += qualified_name(localname, prefix);
                capture_ += '>';
            }
            if (depth_-- == capture_depth_) finish_capture();
            return;
        }
        --depth_;
        if (depth_ == 2) {
            child_open_ = false;
        } else if (depth_ == 1) {
            Element& element = open_element();
            element.closing_text = take_text(element.layout.empty() ? std::string_view() : element_closing_indent);
            open_ = Open::none;
        } else if (depth_ == 0) {
            result_.document.closing_text = take_text(root_closing_indent);
            root_closed_ = true;
        }
    }

    void characters(std::string_view text) {
        if (capture_depth_) {
            close_capture_tag();
            append_escaped_text(capture_, text);
        } else if (depth_ == 1 || depth_ == 2) {
            pending_text_.append(text);
        } else if (depth_ >= 3 && !child_content_reported_ && !is_whitespace(text)) {
            child_content_reported_ = true;
            add("osm.unexpected_content", Severity::warning,
                "text inside an nd, tag or member element is not OSM data and is dropped", {open_element_ref()},
                line());
        }
    }

    void comment(const char* text) {
        const int newlines = static_cast<int>(std::count(text, text + std::strlen(text), '\n'));
        if (capture_depth_) {
            close_capture_tag();
            capture_ += "<!--";
            capture_ += text;
            capture_ += "-->";
            return;
        }
        verbatim(Extra::Kind::comment, text, line() - newlines);
    }

    /// Places a comment or processing instruction that is not inside a captured element.
    void verbatim(Extra::Kind kind, std::string text, int at_line) {
        if (capture_depth_) {
            close_capture_tag();
            capture_ += text;
            return;
        }
        Document& doc = result_.document;
        Extra extra{kind, std::move(text), at_line};
        if (depth_ == 0) {
            (root_seen_ ? doc.epilog : doc.prolog).push_back(std::move(extra));
        } else if (depth_ == 1) {
            const TextIndex before = take_text(top_level_indent);
            doc.extras.push_back(std::move(extra));
            doc.layout.push_back({Document::Slot::Kind::extra, static_cast<std::uint32_t>(doc.extras.size() - 1), before});
        } else if (depth_ == 2) {
            const TextIndex before = take_text(child_indent);
            Element& element = open_element();
            element.extras.push_back(std::move(extra));
            element.layout.push_back(
                {ChildSlot::Kind::extra, static_cast<std::uint32_t>(element.extras.size() - 1), before});
        } else {
            add("osm.unexpected_content", Severity::warning,
                "a comment inside an nd, tag or member element is dropped", {open_element_ref()}, at_line);
        }
    }

    std::string open_element_ref() {
        const Element& element = open_element();
        const ElementType type = open_ == Open::way ? ElementType::way
                                 : open_ == Open::relation ? ElementType::relation
                                                           : ElementType::node;
        return ref(type, element.id);
    }

    void start_root(const xmlChar* localname, const xmlChar* prefix, int nb_namespaces, const xmlChar** namespaces,
                    int nb_attributes, const xmlChar** attributes, int at_line) {
        if (localname != names_.osm || prefix) {
            fail("the root element is <" + qualified_name(localname, prefix) + ">, not <osm>: this is not an OSM XML file",
                 at_line);
            return;
        }
        root_seen_ = true;
        auto& list = result_.document.osm_attributes;
        for (int i = 0; i < nb_namespaces; ++i) {
            const xmlChar* ns_prefix = namespaces[2 * i];
            list.push_back({ns_prefix ? "xmlns:" + std::string(chars(ns_prefix)) : "xmlns",
                            chars(namespaces[2 * i + 1])});
        }
        read_attributes(nb_attributes, attributes, list);
        Document& doc = result_.document;
        const bool usual = nb_namespaces == 0 && plain_start_tag(localname, nb_attributes, attributes);
        doc.osm_start_tag = unusual_start_tag(usual, [&](std::string& out) { markup::osm_start_tag(out, doc); });
    }

    static void read_attributes(int nb_attributes, const xmlChar** attributes, std::vector<Attribute>& out) {
        out.reserve(out.size() + static_cast<std::size_t>(nb_attributes));
        for (int i = 0; i < nb_attributes; ++i) {
            const xmlChar** a = attributes + 5 * i;  // localname, prefix, URI, value, end
            out.push_back({a[1] ? qualified_name(a[0], a[1]) : std::string(chars(a[0])), attribute_value(a[3], a[4])});
        }
    }

    /// `name` is interned in the parser's dictionary, as libxml2's names are.
    static const xmlChar* find_attribute(int nb_attributes, const xmlChar** attributes, const xmlChar* name,
                                         const xmlChar** end) {
        for (int i = 0; i < nb_attributes; ++i) {
            const xmlChar** a = attributes + 5 * i;
            if (!a[1] && a[0] == name) {
                *end = a[4];
                return a[3];
            }
        }
        return nullptr;
    }

    /// The raw value of attribute `name` when it holds no reference (the common case).
    static std::optional<std::string_view> raw_attribute(int nb_attributes, const xmlChar** attributes,
                                                         const xmlChar* name) {
        const xmlChar* end = nullptr;
        const xmlChar* value = find_attribute(nb_attributes, attributes, name, &end);
        if (!value) return std::nullopt;
        return std::string_view(chars(value), static_cast<std::size_t>(end - value));
    }

    static std::optional<std::string> attribute_text(int nb_attributes, const xmlChar** attributes,
                                                     const xmlChar* name) {
        const xmlChar* end = nullptr;
        const xmlChar* value = find_attribute(nb_attributes, attributes, name, &end);
        if (!value) return std::nullopt;
        return attribute_value(value, end);
    }

    void start_top_level(const xmlChar* localname, const xmlChar* prefix, int nb_namespaces,
                         const xmlChar** namespaces, int nb_attributes, const xmlChar** attributes, int at_line) {
        Document& doc = result_.document;
        const bool osm_name = !prefix && nb_namespaces == 0;
        const bool node = osm_name && localname == names_.node;
        const bool way = osm_name && localname == names_.way;
        const bool relation = osm_name && localname == names_.relation;
        if (node || way || relation) {
            const char* type = node ? "node" : way ? "way" : "relation";
            ElementId id = 0;
            const auto raw_id = raw_attribute(nb_attributes, attributes, names_.id);
            if (!raw_id || !parse_integer(*raw_id, id)) {
                const auto id_text = attribute_text(nb_attributes, attributes, names_.id);
                add("osm.bad_id", Severity::error,
                    std::string(type) + (id_text ? " has id='" + *id_text + "', which is not an integer"
                                                 : " has no id attribute") +
                        "; it is not part of the map (and is written back unchanged)",
                    {}, at_line);
                begin_capture(CaptureTarget::top_level, take_text(top_level_indent), at_line);
                capture_start_tag(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
                return;
            }
            const TextIndex before = take_text(top_level_indent);
            Element* element;
            if (node) {
                doc.layout.push_back({Document::Slot::Kind::node, static_cast<std::uint32_t>(doc.nodes.size()), before});
                element = &doc.nodes.emplace_back();
                open_ = Open::node;
            } else if (way) {
                doc.layout.push_back({Document::Slot::Kind::way, static_cast<std::uint32_t>(doc.ways.size()), before});
                element = &doc.ways.emplace_back();
                open_ = Open::way;
            } else {
                doc.layout.push_back(
                    {Document::Slot::Kind::relation, static_cast<std::uint32_t>(doc.relations.size()), before});
                element = &doc.relations.emplace_back();
                open_ = Open::relation;
            }
            element->id = id;
            element->line = at_line;
            read_attributes(nb_attributes, attributes, element->attributes);
            if (node) read_coordinates(doc.nodes.back());
            const bool usual = plain_start_tag(localname, nb_attributes, attributes);
            element->raw_start_tag = unusual_start_tag(usual, [&](std::string& out) {
                if (node) markup::start_tag(out, doc.nodes.back());
                else if (way) markup::start_tag(out, doc.ways.back());
                else markup::start_tag(out, doc.relations.back());
            });
            return;
        }
        const TextIndex before = take_text(top_level_indent);
        if (osm_name && localname == names_.bounds) {
            read_bounds(nb_attributes, attributes, at_line);
        } else {
            add("osm.unknown_element", Severity::info,
                "element <" + qualified_name(localname, prefix) + "> is not OSM data; it is kept and written back "
                "unchanged",
                {}, at_line);
        }
        begin_capture(CaptureTarget::top_level, before, at_line);
        capture_start_tag(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
    }

    void read_coordinates(Node& node) {
        const std::string* lat_text = node.attribute("lat");
        const std::string* lon_text = node.attribute("lon");
        const NumberProblem lat = parse_coordinate(lat_text, 90.0, node.lat);
        const NumberProblem lon = parse_coordinate(lon_text, 180.0, node.lon);
        if (lat == NumberProblem::none && lon == NumberProblem::none) return;
        node.valid_coordinates = false;
        std::string problem = describe(lat, "lat", lat_text, "[-90, 90]");
        const std::string lon_problem = describe(lon, "lon", lon_text, "[-180, 180]");
        if (!problem.empty() && !lon_problem.empty()) problem += " and ";
        problem += lon_problem;
        add("osm.bad_coordinate", Severity::error,
            "node " + std::to_string(node.id) + ' ' + problem + "; it has no usable position", {ref(ElementType::node, node.id)},
            node.line);
    }

    void read_bounds(int nb_attributes, const xmlChar** attributes, int at_line) {
        Bounds bounds;
        struct Field {
            const char* name;
            double limit;
            double* value;
        };
        const Field fields[] = {{"minlat", 90.0, &bounds.minlat},
                                {"minlon", 180.0, &bounds.minlon},
                                {"maxlat", 90.0, &bounds.maxlat},
                                {"maxlon", 180.0, &bounds.maxlon}};
        for (const auto& [name, limit, value] : fields) {
            const auto text = attribute_text(nb_attributes, attributes, intern(name));
            if (parse_coordinate(text ? &*text : nullptr, limit, *value) != NumberProblem::none) {
                add("osm.bad_bounds", Severity::warning,
                    std::string("<bounds> has ") + (text ? name + std::string("='") + *text + "', not a valid coordinate"
                                                         : std::string("no ") + name + " attribute") +
                        "; the bounds are ignored",
                    {}, at_line);
                return;
            }
        }
        if (!result_.document.bounds) result_.document.bounds = bounds;
    }

    void start_child(const xmlChar* localname, const xmlChar* prefix, int nb_namespaces, const xmlChar** namespaces,
                     int nb_attributes, const xmlChar** attributes, int at_line) {
        Element& element = open_element();
        const TextIndex before = take_text(child_indent);
        const bool osm_name = !prefix && nb_namespaces == 0;
        if (element.layout.empty()) element.layout.reserve(16);  // spares most regrowth
        const auto slot = [&](ChildSlot::Kind kind, std::size_t index, RawTagIndex raw) {
            element.layout.push_back({kind, static_cast<std::uint32_t>(index), before, raw});
            child_open_ = true;
            child_content_reported_ = false;
        };
        const auto keep_verbatim = [&](std::string code, Severity severity, std::string message) {
            add(std::move(code), severity, std::move(message), {open_element_ref()}, at_line);
            begin_capture(CaptureTarget::child, before, at_line);
            capture_start_tag(localname, prefix, nb_namespaces, namespaces, nb_attributes, attributes);
        };
        const auto owner = [this] { return open_element_ref(); };  // only for messages
        if (osm_name && localname == names_.tag) {
            auto key = attribute_text(nb_attributes, attributes, names_.k);
            auto value = attribute_text(nb_attributes, attributes, names_.v);
            if (!key || !value) {
                keep_verbatim("osm.bad_tag", Severity::warning,
                              owner() + " has a <tag> without " + (key ? "v" : "k") +
                                  "; it is ignored (and written back unchanged)");
                return;
            }
            warn_other_attributes(nb_attributes, attributes, {names_.k, names_.v}, "tag", at_line);
            if (element.tags.empty()) element.tags.reserve(8);
            element.tags.push_back({std::move(*key), std::move(*value)});
            const Tag& tag = element.tags.back();
            const bool usual = nb_attributes == 2 && attributes[0] == names_.k && attributes[5] == names_.v &&
                               plain_start_tag(localname, nb_attributes, attributes);
            const RawTagIndex raw = unusual_start_tag(usual, [&](std::string& out) {
                markup::start_tag(out, tag, {ElementType::node, 0});
            });
            slot(ChildSlot::Kind::tag, element.tags.size() - 1, raw);
        } else if (osm_name && open_ == Open::way && localname == names_.nd) {
            const auto raw = raw_attribute(nb_attributes, attributes, names_.ref);
            ElementId id = 0;
            if (!raw || !parse_integer(*raw, id)) {
                const auto text = attribute_text(nb_attributes, attributes, names_.ref);
                keep_verbatim("osm.bad_id", Severity::error,
                              owner() + " has an <nd> " + (text ? "with ref='" + *text + "', which is not an integer" : "without ref") +
                                  "; it is left out of the way (and written back unchanged)");
                return;
            }
            warn_other_attributes(nb_attributes, attributes, {names_.ref}, "nd", at_line);
            auto& way = result_.document.ways.back();
            if (way.nodes.empty()) way.nodes.reserve(8);
            way.nodes.push_back(id);
            const bool usual = nb_attributes == 1 && attributes[0] == names_.ref && canonical_integer(*raw) &&
                               plain_start_tag(localname, nb_attributes, attributes);
            const RawTagIndex raw_tag =
                unusual_start_tag(usual, [&](std::string& out) { markup::nd_start_tag(out, id); });
            slot(ChildSlot::Kind::nd, way.nodes.size() - 1, raw_tag);
        } else if (osm_name && open_ == Open::relation && localname == names_.member) {
            const auto type = attribute_text(nb_attributes, attributes, names_.type);
            const auto text = attribute_text(nb_attributes, attributes, names_.ref);
            Member member;
            ElementId id = 0;
            if (!type || (*type != "node" && *type != "way" && *type != "relation")) {
                keep_verbatim("osm.bad_member", Severity::error,
                              owner() + " has a <member> " + (type ? "of type '" + *type + "'" : "without type") +
                                  " (expected node, way or relation); it is left out of the relation");
                return;
            }
            if (!text || !parse_integer(*text, id)) {
                keep_verbatim("osm.bad_id", Severity::error,
                              owner() + " has a <member> " + (text ? "with ref='" + *text + "', which is not an integer" : "without ref") +
                                  "; it is left out of the relation (and written back unchanged)");
                return;
            }
            warn_other_attributes(nb_attributes, attributes, {names_.type, names_.ref, names_.role}, "member", at_line);
            member.type = *type == "node" ? ElementType::node : *type == "way" ? ElementType::way : ElementType::relation;
            member.ref = id;
            if (auto role = attribute_text(nb_attributes, attributes, names_.role)) member.role = std::move(*role);
            auto& relation = result_.document.relations.back();
            relation.members.push_back(std::move(member));
            const Member& added = relation.members.back();
            number_.clear();
            markup::append_number(number_, id);
            const bool usual = nb_attributes == 3 && attributes[0] == names_.type &&
                               attribute_is(attributes, 1, names_.ref, number_) && attributes[10] == names_.role &&
                               plain_start_tag(localname, nb_attributes, attributes);
            const RawTagIndex raw = unusual_start_tag(usual, [&](std::string& out) {
                markup::start_tag(out, added, {ElementType::relation, relation.id});
            });
            slot(ChildSlot::Kind::member, relation.members.size() - 1, raw);
        } else {
            keep_verbatim("osm.unknown_element", Severity::info,
                          "element <" + qualified_name(localname, prefix) + "> inside " + owner() +
                              " is not OSM data; it is kept and written back unchanged");
        }
    }

    void warn_other_attributes(int nb_attributes, const xmlChar** attributes, std::initializer_list<const xmlChar*> known,
                               const char* what, int at_line) {
        if (nb_attributes <= static_cast<int>(known.size())) {
            bool all_known = true;
            for (int i = 0; i < nb_attributes && all_known; ++i) {
                const xmlChar** a = attributes + 5 * i;
                all_known = !a[1] && std::find(known.begin(), known.end(), a[0]) != known.end();
            }
            if (all_known) return;
        }
        const std::string owner = open_element_ref();
        add("osm.dropped_attribute", Severity::warning,
            std::string("a <") + what + "> of " + owner + " has attributes other than the OSM ones; they are ignored",
            {owner}, at_line);
    }

    // --- start tags as written ---------------------------------------------------------------

    /// Finds the start tag being reported in libxml2's buffer: at the start callback the
    /// input stands on its closing '>' or "/>", and the tag (which holds no '<') is still
    /// in the buffer, since libxml2 keeps what precedes its position when it shrinks.
    void locate_start_tag() noexcept {
        raw_found_ = false;
        const xmlParserInputPtr input = ctxt_->input;
        if (!input || !input->cur || !input->base || input->cur >= input->end) return;
        const xmlChar* end = input->cur;
        if (*end != '>' && *end != '/') return;
        const void* begin_found = ::memrchr(input->base, '<', static_cast<std::size_t>(end - input->base));
        if (!begin_found) return;
        const auto* begin = static_cast<const xmlChar*>(begin_found);
        raw_ = std::string_view(chars(begin), static_cast<std::size_t>(end - begin));
        raw_empty_form_ = *end == '/';
        raw_found_ = true;
    }

    /// Whether the start tag as written is "<name", then " name='value'" for each attribute
    /// in order with its value exactly as in the file (libxml2 passed a pointer into its
    /// buffer: plain ASCII without '&', '<' or '\'') and free of '"' and '>', then nothing
    /// before '>' or one space before "/>". Such a tag is what the writer writes of the
    /// attributes; a false answer only means "render and compare".
    bool plain_start_tag(const xmlChar* localname, int nb_attributes, const xmlChar** attributes) const noexcept {
        const char* p = raw_.data();
        const char* const end = p + raw_.size();
        const std::size_t name_length = std::strlen(chars(localname));
        if (static_cast<std::size_t>(end - p) < 1 + name_length || std::memcmp(p + 1, localname, name_length) != 0)
            return false;
        p += 1 + name_length;
        for (int i = 0; i < nb_attributes; ++i) {
            const xmlChar** a = attributes + 5 * i;
            if (a[1]) return false;
            // libxml2 read the name from this tag, so a value that starts right where
            // " name='" would end means exactly that text precedes it (one space, no
            // spaces around '=', single quotes).
            const char* value = p + std::strlen(chars(a[0])) + 3;
            if (chars(a[3]) != value || *p != ' ' || value[-1] != '\'' || value[-2] != '=') return false;
            p = value;
            const std::size_t v = static_cast<std::size_t>(a[4] - a[3]);
            if (static_cast<std::size_t>(end - p) < v + 1 || p[v] != '\'') return false;
            if (has_quote_or_greater(p, v)) return false;  // the writer escapes those
            p += v + 1;
        }
        return raw_empty_form_ ? end - p == 1 && *p == ' ' : p == end;
    }

    /// Whether attribute `i` is `name` and its text as written is `text`.
    static bool attribute_is(const xmlChar** attributes, int i, const xmlChar* name, std::string_view text) noexcept {
        const xmlChar** a = attributes + 5 * i;
        return a[0] == name && std::string_view(chars(a[3]), static_cast<std::size_t>(a[4] - a[3])) == text;
    }

    /// Keeps the start tag as written when it differs from what the writer makes of the
    /// element (`render`), which is rare; returns its index or no_raw_tag.
    /// `usual`: what plain_start_tag and the kind's own checks say (true: nothing to keep).
    template <typename Render>
    RawTagIndex unusual_start_tag(bool usual, Render&& render) {
        if (!raw_found_ || usual) return no_raw_tag;
        scratch_.clear();
        try {
            render(scratch_);
        } catch (const WriteError&) {
            return no_raw_tag;  // not reachable with what libxml2 accepts; never fatal here
        }
        if (raw_.size() >= scratch_.size() && raw_.compare(0, scratch_.size(), scratch_) == 0 &&
            raw_.substr(scratch_.size()) == (raw_empty_form_ ? " " : ""))
            return no_raw_tag;
        auto& raw_tags = result_.document.raw_tags;
        raw_tags.push_back({std::string(raw_), markup::fingerprint(scratch_)});
        return static_cast<RawTagIndex>(raw_tags.size());
    }

    // --- verbatim capture ------------------------------------------------------------------

    void begin_capture(CaptureTarget target, TextIndex before, int at_line) {
        capture_target_ = target;
        capture_text_ = before;
        capture_line_ = at_line;
        capture_.clear();
        capture_tag_open_ = false;
        capture_depth_ = depth_ + 1;
    }

    void close_capture_tag() {
        if (capture_tag_open_) {
            capture_ += '>';
            capture_tag_open_ = false;
        }
    }

    void capture_start_tag(const xmlChar* localname, const xmlChar* prefix, int nb_namespaces,
                           const xmlChar** namespaces, int nb_attributes, const xmlChar** attributes) {
        close_capture_tag();
        capture_tag_open_ = true;
        capture_tag_raw_ = raw_found_;
        if (raw_found_) {  // as written: the tag parsed, so it is well-formed
            capture_ += raw_;
            return;
        }
        capture_ += '<';
        capture_ += qualified_name(localname, prefix);
        for (int i = 0; i < nb_namespaces; ++i) {
            capture_ += " xmlns";
            if (namespaces[2 * i]) {
                capture_ += ':';
                capture_ += chars(namespaces[2 * i]);
            }
            capture_ += "='";
            append_escaped_attribute(capture_, chars(namespaces[2 * i + 1]));
            capture_ += '\'';
        }
        for (int i = 0; i < nb_attributes; ++i) {
            const xmlChar** a = attributes + 5 * i;
            capture_ += ' ';
            capture_ += qualified_name(a[0], a[1]);
            capture_ += "='";
            append_escaped_attribute(capture_, attribute_value(a[3], a[4]));
            capture_ += '\'';
        }
    }

    void finish_capture() {
        capture_depth_ = 0;
        Document& doc = result_.document;
        Extra extra{Extra::Kind::element, std::move(capture_), capture_line_};
        capture_.clear();
        if (capture_target_ == CaptureTarget::top_level) {
            doc.extras.push_back(std::move(extra));
            doc.layout.push_back(
                {Document::Slot::Kind::extra, static_cast<std::uint32_t>(doc.extras.size() - 1), capture_text_});
        } else if (capture_target_ == CaptureTarget::child) {
            Element& element = open_element();
            element.extras.push_back(std::move(extra));
            element.layout.push_back(
                {ChildSlot::Kind::extra, static_cast<std::uint32_t>(element.extras.size() - 1), capture_text_});
        }
    }

    // --- checks across elements ---------------------------------------------------------------

    void check_references() {
        Document& doc = result_.document;
        doc.reindex();
        for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
            const Node& node = doc.nodes[i];
            const Node& first = *doc.find_node(node.id);
            if (&first == &node) continue;
            const bool same = first.valid_coordinates == node.valid_coordinates &&
                              (!node.valid_coordinates || (first.lat == node.lat && first.lon == node.lon));
            duplicate(ElementType::node, first, node, same,
                      same ? "the same coordinates" : "different coordinates");
        }
        for (std::size_t i = 0; i < doc.ways.size(); ++i) {
            const Way& way = doc.ways[i];
            const Way& first = *doc.find_way(way.id);
            if (&first == &way) continue;
            const bool same = first.nodes == way.nodes && same_tags(first, way);
            duplicate(ElementType::way, first, way, same, same ? "the same nodes and tags" : "different nodes or tags");
        }
        for (std::size_t i = 0; i < doc.relations.size(); ++i) {
            const Relation& relation = doc.relations[i];
            const Relation& first = *doc.find_relation(relation.id);
            if (&first == &relation) continue;
            bool same = same_tags(first, relation) && first.members.size() == relation.members.size();
            for (std::size_t m = 0; same && m < relation.members.size(); ++m) {
                const Member &a = first.members[m], &b = relation.members[m];
                same = a.type == b.type && a.ref == b.ref && a.role == b.role;
            }
            duplicate(ElementType::relation, first, relation, same,
                      same ? "the same members and tags" : "different members or tags");
        }
        std::unordered_set<ElementId> reported;
        for (const Way& way : doc.ways) {
            if (way.nodes.size() < 2) {
                add("osm.way_too_short", Severity::error,
                    "way " + std::to_string(way.id) + " has " + std::to_string(way.nodes.size()) +
                        (way.nodes.size() == 1 ? " node" : " nodes") + "; a way needs at least 2",
                    {ref(ElementType::way, way.id)}, way.line);
            }
            reported.clear();
            for (const ElementId node : way.nodes) {
                if (doc.find_node(node) || !reported.insert(node).second) continue;
                add("osm.missing_node", Severity::error,
                    "way " + std::to_string(way.id) + " refers to node " + std::to_string(node) +
                        ", which is not in the file",
                    {ref(ElementType::way, way.id), ref(ElementType::node, node)}, way.line);
            }
        }
    }

    static bool same_tags(const Element& a, const Element& b) {
        if (a.tags.size() != b.tags.size()) return false;
        for (std::size_t i = 0; i < a.tags.size(); ++i) {
            if (a.tags[i].key != b.tags[i].key || a.tags[i].value != b.tags[i].value) return false;
        }
        return true;
    }

    void duplicate(ElementType type, const Element& first, const Element& again, bool same, const char* how) {
        add("osm.duplicate_id", same ? Severity::warning : Severity::error,
            std::string(to_string(type)) + ' ' + std::to_string(again.id) + " appears twice (lines " +
                std::to_string(first.line) + " and " + std::to_string(again.line) + ") with " + how +
                "; the first one is used",
            {ref(type, again.id)}, again.line);
    }
};

}  // namespace

ReadResult read_string(std::string_view xml, const std::string& source_name) {
    ReadResult result;
    {
        Parser parser(source_name, result);
        parser.expect_size(xml.size());
        for (std::size_t offset = 0; offset < xml.size(); offset += chunk_size) {
            parser.feed(xml.data() + offset, std::min(chunk_size, xml.size() - offset));
        }
        parser.finish();
    }
    return result;
}

ReadResult read_file(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw ReadError(path, 0, std::string("cannot open the file: ") + std::strerror(errno));
    ReadResult result;
    {
        Parser parser(path, result);
        struct stat info;
        if (::fstat(::fileno(file.get()), &info) == 0 && S_ISREG(info.st_mode))
            parser.expect_size(static_cast<std::size_t>(info.st_size));
        std::vector<char> buffer(chunk_size);
        for (;;) {
            const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), file.get());
            if (got > 0) parser.feed(buffer.data(), got);
            if (got < buffer.size()) {
                if (std::ferror(file.get())) throw ReadError(path, 0, std::string("cannot read the file: ") + std::strerror(errno));
                break;
            }
        }
        parser.finish();
    }
    return result;
}

}  // namespace osmag::io
