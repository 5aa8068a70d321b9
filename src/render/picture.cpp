// SVG pictures of osmAG floors. Plain string building: the picture is a few thousand
// elements, and keeping the text in one std::string makes a floor of the real map take a
// few milliseconds. Every coordinate is converted to pixels here (no SVG transforms with a
// scale), so stroke widths and text sizes stay in pixels whatever the map's size.
#include "osmag/render/picture.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "osmag/io/xml_text.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::render {
namespace {

using model::AreaType;
using model::LocalPoint;

// ---------------------------------------------------------------- style

struct AreaStyle {
    const char* fill;
    const char* legend;
};

AreaStyle area_style(AreaType type) {
    switch (type) {
        case AreaType::room: return {"#fbe3c0", "room"};
        case AreaType::corridor: return {"#dde8f3", "corridor"};
        case AreaType::stairs: return {"url(#osmag-stairs)", "stairs"};
        case AreaType::elevator: return {"#cfe8cf", "elevator"};
        case AreaType::structure: return {"#eeece6", "structure (outline)"};
        case AreaType::inner: return {"#e4efd9", "inner"};
        case AreaType::unknown: break;
    }
    return {"#e6e6e6", "other area type"};
}
constexpr const char* stairs_base = "#e2d6f1";
constexpr const char* wall_colour = "#3b3b3b";
constexpr const char* structure_stroke = "#a39e93";

enum class PassageKind { door, vertical, unresolved };
const char* passage_colour(PassageKind kind) {
    switch (kind) {
        case PassageKind::door: return "#1e9e4a";
        case PassageKind::vertical: return "#8e3fb5";
        case PassageKind::unresolved: return "#e07b00";
    }
    return "#1e9e4a";
}
const char* passage_class(PassageKind kind) {
    switch (kind) {
        case PassageKind::door: return "passage door";
        case PassageKind::vertical: return "passage vertical";
        case PassageKind::unresolved: return "passage unresolved";
    }
    return "passage";
}

const char* severity_colour(Severity s) {
    switch (s) {
        case Severity::error: return "#d7191c";
        case Severity::warning: return "#f08c00";
        case Severity::info: return "#2c7bb6";
    }
    return "#d7191c";
}
const char* severity_text_colour(Severity s) {
    switch (s) {
        case Severity::error: return "#a50f15";
        case Severity::warning: return "#a35c00";
        case Severity::info: return "#1f5a87";
    }
    return "#a50f15";
}

constexpr const char* route_colour = "#1565c0";
constexpr const char* start_colour = "#1b9e3e";
constexpr const char* goal_colour = "#c62828";
constexpr const char* floor_change_colour = "#8e3fb5";

// Layout, in pixels.
constexpr double margin = 16, gap = 18, panel_pad = 12, panel_header = 26, title_height = 34;
constexpr double legend_cell = 250, legend_row = 20, legend_top = 14;
constexpr double char_width_em = 0.6;  // DejaVu Sans / Verdana average advance, em

// ---------------------------------------------------------------- text helpers

void append_number(std::string& out, double v) {
    char buffer[32];
    if (!std::isfinite(v)) v = 0;
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 2);
    std::size_t n = std::size_t(r.ptr - buffer);
    // 12.50 → 12.5, 3.00 → 3: shorter files, same picture.
    while (n > 0 && buffer[n - 1] == '0') --n;
    if (n > 0 && buffer[n - 1] == '.') --n;
    if (n == 2 && buffer[0] == '-' && buffer[1] == '0') n = 1, buffer[0] = '0';
    out.append(buffer, n);
}

// Map text may hold anything; what XML cannot carry becomes '?'.
std::string xml_safe(std::string_view text, bool attribute) {
    std::string out;
    if (attribute ? io::append_escaped_attribute(out, text) : io::append_escaped_text(out, text)) return out;
    std::string ascii;
    for (char c : text) ascii += (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) ? c : '?';
    out.clear();
    attribute ? io::append_escaped_attribute(out, ascii) : io::append_escaped_text(out, ascii);
    return out;
}

std::size_t utf8_length(std::string_view text) {
    std::size_t n = 0;
    for (char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
}

double text_width(std::string_view text, double font_px) { return double(utf8_length(text)) * char_width_em * font_px; }

// ---------------------------------------------------------------- geometry helpers

struct Box {
    double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
    bool empty = true;
    void add(double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        if (empty) {
            min_x = max_x = x, min_y = max_y = y, empty = false;
            return;
        }
        min_x = std::min(min_x, x), max_x = std::max(max_x, x);
        min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
    double width() const { return max_x - min_x; }
    double height() const { return max_y - min_y; }
};

struct Rect {
    double x0, y0, x1, y1;
    bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

double shoelace(const std::vector<LocalPoint>& ring) {
    double twice = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const auto& a = ring[i];
        const auto& b = ring[(i + 1) % ring.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return std::abs(twice) / 2;
}

/// Crossings of the horizontal (vertical = false) or vertical line at `at` with the ring,
/// as sorted coordinates along the line; pairs of them bound the inside (even-odd).
std::vector<double> crossings(const std::vector<LocalPoint>& ring, double at, bool vertical) {
    std::vector<double> hits;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const auto& a = ring[i];
        const auto& b = ring[(i + 1) % ring.size()];
        const double ua = vertical ? a.x : a.y, ub = vertical ? b.x : b.y;
        const double va = vertical ? a.y : a.x, vb = vertical ? b.y : b.x;
        // Half-open rule: each vertex counted once.
        if ((ua <= at) != (ub <= at)) hits.push_back(va + (at - ua) / (ub - ua) * (vb - va));
    }
    std::sort(hits.begin(), hits.end());
    return hits;
}

/// Where a label fits best: the midpoint of the widest inside interval of a few
/// horizontal lines, and the inside extent of the vertical line through it.
struct LabelSpot {
    double x = 0, y = 0;     ///< local frame
    double width_m = 0;      ///< inside extent along x through the spot
    double height_m = 0;     ///< inside extent along y through the spot
};

std::optional<LabelSpot> label_spot(const std::vector<LocalPoint>& ring, const Box& box) {
    std::optional<LabelSpot> best;
    for (const double f : {0.5, 0.35, 0.65, 0.2, 0.8}) {
        const double y = box.min_y + f * box.height();
        const auto hits = crossings(ring, y, false);
        for (std::size_t k = 0; k + 1 < hits.size(); k += 2) {
            const double w = hits[k + 1] - hits[k];
            const double x = (hits[k] + hits[k + 1]) / 2;
            const auto vertical = crossings(ring, x, true);
            double h = 0;
            double cy = y;
            for (std::size_t m = 0; m + 1 < vertical.size(); m += 2) {
                if (vertical[m] <= y && y <= vertical[m + 1]) {
                    h = vertical[m + 1] - vertical[m];
                    // Centre vertically too when the spot is near the middle anyway.
                    cy = (vertical[m] + vertical[m + 1]) / 2;
                }
            }
            const double score = std::min(w, 3 * h) * std::min(h, 3 * w);
            if (!best || score > std::min(best->width_m, 3 * best->height_m) * std::min(best->height_m, 3 * best->width_m))
                best = LabelSpot{x, cy, w, h};
        }
        if (best && f == 0.5 && best->width_m > 0.6 * box.width()) break;  // the middle line is good enough
    }
    return best;
}

bool levels_contain(const model::LevelSet& set, double level) { return set.contains(level); }

// ---------------------------------------------------------------- drawing

struct Panel {
    double level = 0;
    double x = 0, y = 0;  ///< top-left of the panel frame, pixels
};

struct LegendItem {
    enum class Swatch { fill, line, dashed_line, circle, diamond, ring } swatch;
    std::string colour;
    std::string label;
    std::string stroke;  ///< for fill swatches
};

class Drawing {
public:
    Drawing(const model::AreaGraph& graph, const PictureOptions& options, const Route* route,
            const Diagnostics* diagnostics)
        : graph_(graph), options_(options), route_(route), diagnostics_(diagnostics) {}

    Picture draw();

private:
    // local frame → pixels within the picture, for the panel being drawn
    double px(double x) const { return panel_x_ + panel_pad + (x - box_.min_x) * scale_; }
    double py(double y) const { return panel_y_ + panel_header + panel_pad + (box_.max_y - y) * scale_; }
    void point(double x, double y) {
        append_number(svg_, px(x));
        svg_ += ',';
        append_number(svg_, py(y));
    }
    void number(double v) { append_number(svg_, v); }
    void attr(const char* name, double v) {
        svg_ += ' ';
        svg_ += name;
        svg_ += "=\"";
        number(v);
        svg_ += '"';
    }
    void attr(const char* name, const std::string& v) {
        svg_ += ' ';
        svg_ += name;
        svg_ += "=\"";
        svg_ += xml_safe(v, true);
        svg_ += '"';
    }
    void text(double x, double y, const std::string& content, double size, const char* fill,
              const char* extra = "", const char* anchor = "middle", const char* klass = "label");

    bool area_drawn(const model::Area& area, double level) const {
        if (options_.leaves_only && !area.is_leaf()) return false;
        return (unlevelled_ || levels_contain(area.levels, level)) && !area.polygon.empty();
    }
    /// The candidates for a floor: the map's per-level index, or every area of a map
    /// without levels.
    const std::vector<model::AreaIndex>& areas_for(double level) const {
        return unlevelled_ ? all_areas_ : graph_.areas_on_level(level);
    }
    bool on_floor(double point_level, double level) const { return unlevelled_ || point_level == level; }
    bool passage_drawn(const model::Passage& passage, double level) const;
    PassageKind passage_kind(const model::Passage& passage) const;
    std::vector<double> diagnostic_levels(const Diagnostic& d) const;
    bool diagnostic_shown(const Diagnostic& d, double level) const;

    void choose_levels();
    void measure();
    void layout();
    void defs();
    void draw_panel(const Panel& panel);
    void draw_areas(double level, std::vector<model::AreaIndex>& labelled);
    void draw_area_label(const model::Area& area);
    void draw_passages(double level);
    void draw_diagnostics(double level);
    void draw_route(double level);
    void draw_north_arrow();
    void draw_legend(double top);
    bool place_label(double anchor_x, double anchor_y, double w, double h, double offset, Rect& where);

    const model::AreaGraph& graph_;
    const PictureOptions& options_;
    const Route* route_;
    const Diagnostics* diagnostics_;

    std::vector<double> levels_;
    bool unlevelled_ = false;  ///< the map uses no level at all: one panel with everything
    std::vector<model::AreaIndex> all_areas_;
    Box box_;
    int cols_ = 1, rows_ = 1;
    double scale_ = 1;  ///< pixels per metre
    int width_ = 0, height_ = 0;
    double panels_x_ = 0, panels_y_ = 0, panel_w_ = 0, panel_h_ = 0, legend_h_ = 0;
    double panel_x_ = 0, panel_y_ = 0;
    std::vector<LegendItem> legend_;
    std::vector<Rect> placed_;  ///< labels placed on the current panel (diagnostics, route)
    std::string svg_;
    PictureStats stats_;
};

void Drawing::text(double x, double y, const std::string& content, double size, const char* fill, const char* extra,
                   const char* anchor, const char* klass) {
    svg_ += "<text class=\"";
    svg_ += klass;
    svg_ += '"';
    attr("x", x);
    attr("y", y);
    attr("font-size", size);
    svg_ += " text-anchor=\"";
    svg_ += anchor;
    svg_ += "\" fill=\"";
    svg_ += fill;
    svg_ += '"';
    svg_ += extra;
    svg_ += '>';
    svg_ += xml_safe(content, false);
    svg_ += "</text>\n";
}

bool Drawing::passage_drawn(const model::Passage& passage, double level) const {
    if (passage.points.size() < 2) return false;
    if (unlevelled_) return true;
    if (!passage.levels.empty()) return passage.levels.contains(level);
    for (const auto* end : {&passage.from, &passage.to})
        if (end->resolved() && graph_.area(end->target).levels.contains(level)) return true;
    return false;
}

PassageKind Drawing::passage_kind(const model::Passage& passage) const {
    if (!passage.from.resolved() || !passage.to.resolved()) return PassageKind::unresolved;
    const auto& a = graph_.area(passage.from.target).levels;
    const auto& b = graph_.area(passage.to.target).levels;
    // A vertical link: its areas share no level, or the passage is tagged with a level one
    // of its areas is not on (the real map's level-2 doors into level-1 elevators).
    if (a.empty() || b.empty()) return PassageKind::door;  // no level to differ in
    if (!a.intersects(b)) return PassageKind::vertical;
    if (!passage.levels.empty() && (!passage.levels.intersects(a) || !passage.levels.intersects(b)))
        return PassageKind::vertical;
    return PassageKind::door;
}

std::vector<double> Drawing::diagnostic_levels(const Diagnostic& d) const {
    if (d.location && !d.location->level.empty()) {
        if (const auto set = model::LevelSet::parse(d.location->level)) return set->values();
    }
    return {};
}

bool Drawing::diagnostic_shown(const Diagnostic& d, double level) const {
    if (static_cast<int>(d.severity) < static_cast<int>(options_.min_severity)) return false;
    if (d.shapes.empty() && !d.location) return false;
    const auto levels = diagnostic_levels(d);
    return unlevelled_ || levels.empty() || std::find(levels.begin(), levels.end(), level) != levels.end();
}

void Drawing::choose_levels() {
    const auto& used = graph_.levels();
    if (options_.levels.empty() && used.empty() && !graph_.areas().empty()) {
        // A map without `level` tags (one floor): draw it all in one panel.
        unlevelled_ = true;
        levels_ = {0.0};
        for (const auto& area : graph_.areas()) all_areas_.push_back(area.index);
    } else if (options_.levels.empty()) {
        levels_ = used;
    } else {
        for (double level : options_.levels) {
            if (std::find(used.begin(), used.end(), level) == used.end()) {
                std::string list;
                for (double l : used) list += (list.empty() ? "" : ", ") + model::level_to_string(l);
                throw RenderError("the map has no level " + model::level_to_string(level) +
                                  (list.empty() ? std::string(" (it uses none)") : " (levels: " + list + ")"));
            }
            if (std::find(levels_.begin(), levels_.end(), level) == levels_.end()) levels_.push_back(level);
        }
    }
    if (levels_.empty()) throw RenderError("the map has no areas with a level: nothing to draw");
}

void Drawing::measure() {
    // One frame for every panel, so that floors of one building line up.
    for (double level : levels_) {
        for (auto index : areas_for(level)) {
            const auto& area = graph_.area(index);
            if (!area_drawn(area, level)) continue;
            for (const auto& p : area.polygon) box_.add(p.x, p.y);
        }
    }
    if (route_) {
        for (const auto& p : route_->points)
            if (unlevelled_ || std::find(levels_.begin(), levels_.end(), p.level) != levels_.end()) box_.add(p.x, p.y);
    }
    if (box_.empty) box_.add(0, 0);
    // At least 2 m each way, so a lone point or a sliver still gets a sensible picture.
    const double cx = (box_.min_x + box_.max_x) / 2, cy = (box_.min_y + box_.max_y) / 2;
    if (box_.width() < 2) box_.min_x = cx - 1, box_.max_x = cx + 1;
    if (box_.height() < 2) box_.min_y = cy - 1, box_.max_y = cy + 1;
}

void Drawing::layout() {
    if (options_.width < 200) throw RenderError("width must be at least 200 pixels");
    if (options_.height != 0 && options_.height < 150) throw RenderError("height must be at least 150 pixels (or 0)");
    if (options_.width > 20000 || options_.height > 20000) throw RenderError("width and height must be at most 20000 pixels");
    width_ = options_.width;
    const int n = int(levels_.size());
    cols_ = n <= 3 ? n : int(std::ceil(std::sqrt(double(n))));
    rows_ = (n + cols_ - 1) / cols_;
    const double title_h = options_.title.empty() ? 0 : title_height;
    // The legend is built before layout so its height is known.
    const std::size_t cells = legend_.size() + 1;  // + the scale bar
    const int legend_cols = std::max(1, int((width_ - 2 * margin) / legend_cell));
    const std::size_t legend_rows = options_.legend ? (cells + legend_cols - 1) / legend_cols : 0;
    legend_h_ = options_.legend ? legend_top + double(legend_rows) * legend_row + 6 : 0;

    const double avail_w = (width_ - 2 * margin - (cols_ - 1) * gap) / cols_ - 2 * panel_pad;
    scale_ = avail_w / box_.width();
    if (options_.height > 0) {
        const double avail_h = options_.height - 2 * margin - title_h - legend_h_ - (rows_ - 1) * gap -
                               rows_ * (panel_header + 2 * panel_pad);
        scale_ = std::min(scale_, avail_h / (rows_ * box_.height()));
        height_ = options_.height;
    }
    if (!(scale_ > 0)) throw RenderError("the picture is too small for " + std::to_string(n) + " floor(s) and the legend");
    panel_w_ = box_.width() * scale_ + 2 * panel_pad;
    panel_h_ = box_.height() * scale_ + 2 * panel_pad + panel_header;
    const double block_w = cols_ * panel_w_ + (cols_ - 1) * gap;
    const double block_h = rows_ * panel_h_ + (rows_ - 1) * gap;
    if (options_.height == 0) height_ = int(std::ceil(2 * margin + title_h + block_h + legend_h_));
    panels_x_ = (width_ - block_w) / 2;
    const double free_h = height_ - 2 * margin - title_h - legend_h_ - block_h;
    panels_y_ = margin + title_h + std::max(0.0, free_h / 2);
    stats_.metres_per_pixel = 1 / scale_;
}

void Drawing::defs() {
    svg_ += "<defs>\n";
    // Stairs: steps as stripes over the stairs colour.
    svg_ += "<pattern id=\"osmag-stairs\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
            "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"";
    svg_ += stairs_base;
    svg_ += "\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#a98bd0\" stroke-width=\"2\"/></pattern>\n";
    for (std::size_t k = 0; k < levels_.size(); ++k) {
        const double x = panels_x_ + double(k % cols_) * (panel_w_ + gap);
        const double y = panels_y_ + double(k / cols_) * (panel_h_ + gap);
        svg_ += "<clipPath id=\"osmag-clip-" + std::to_string(k) + "\"><rect";
        attr("x", x + 1);
        attr("y", y + panel_header + 1);
        attr("width", panel_w_ - 2);
        attr("height", panel_h_ - panel_header - 2);
        svg_ += "/></clipPath>\n";
    }
    svg_ += "</defs>\n";
}

void Drawing::draw_areas(double level, std::vector<model::AreaIndex>& labelled) {
    // Outlines first, then by depth and size: children over their parents, small over big.
    struct Item {
        model::AreaIndex index;
        int depth;
        double area;
    };
    std::vector<Item> items;
    for (auto index : areas_for(level)) {
        const auto& area = graph_.area(index);
        if (!area_drawn(area, level)) continue;
        int depth = 0;
        for (auto p = area.parent; p != model::no_index && depth < 64; p = graph_.area(p).parent) ++depth;
        items.push_back({index, area.type == AreaType::structure ? -1 : depth, shoelace(area.polygon)});
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
        return a.depth != b.depth ? a.depth < b.depth : a.area > b.area;
    });
    const double wall_px = std::clamp(0.15 * scale_, 0.8, 2.2);
    svg_ += "<g class=\"areas\">\n";
    for (const auto& item : items) {
        const auto& area = graph_.area(item.index);
        const bool structure = area.type == AreaType::structure;
        svg_ += "<path class=\"area ";
        svg_ += model::to_string(area.type);
        svg_ += '"';
        attr("data-ref", area.ref().str());
        if (!area.name.empty()) attr("data-name", area.name);
        svg_ += " d=\"M";
        for (std::size_t i = 0; i < area.polygon.size(); ++i) {
            if (i) svg_ += ' ';
            point(area.polygon[i].x, area.polygon[i].y);
        }
        if (area.closed) svg_ += 'Z';
        svg_ += "\" fill=\"";
        svg_ += area_style(area.type).fill;
        if (structure) {
            svg_ += "\" fill-opacity=\"0.7\" stroke=\"";
            svg_ += structure_stroke;
            svg_ += "\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"";
        } else {
            svg_ += "\" stroke=\"";
            svg_ += wall_colour;
            svg_ += "\" stroke-width=\"";
            number(wall_px);
            svg_ += "\" stroke-linejoin=\"round\"";
        }
        svg_ += "/>\n";
        ++stats_.areas;
        if (!structure) labelled.push_back(item.index);
    }
    svg_ += "</g>\n";
}

void Drawing::draw_area_label(const model::Area& area) {
    Box box;
    for (const auto& p : area.polygon) box.add(p.x, p.y);
    if (area.polygon.size() < 3) return;
    const auto spot = label_spot(area.polygon, box);
    if (!spot) return;
    const double w = spot->width_m * scale_, h = spot->height_m * scale_;
    const double cx = px(spot->x), cy = py(spot->y);
    const bool icon = area.type == AreaType::elevator || area.type == AreaType::stairs;
    double icon_size = icon ? std::min(18.0, 0.45 * std::min(w, h)) : 0;
    if (icon_size < 8) icon_size = 0;

    std::string name = area.name;
    double font = 0;
    bool rotate = false;
    if (options_.labels && !name.empty()) {
        const double n = double(std::max<std::size_t>(1, utf8_length(name)));
        const auto fit = [&](double along, double across) {
            return std::min({12.5, 0.88 * along / (n * char_width_em), 0.55 * across});
        };
        font = fit(w, h - icon_size);
        const double font_rotated = fit(h, w);
        if (font < 7 && font_rotated > font * 1.25 && icon_size == 0) font = font_rotated, rotate = true;
        if (font < 6.5) font = 0;
    }
    const double block = icon_size + (font > 0 && icon_size > 0 ? 2 : 0) + (rotate ? 0 : font);
    const double top = cy - block / 2;
    if (icon_size > 0) {
        const double ix = cx, iy = top + icon_size / 2, r = icon_size / 2;
        svg_ += "<g class=\"icon ";
        svg_ += model::to_string(area.type);
        svg_ += "\">";
        svg_ += "<rect";
        attr("x", ix - r);
        attr("y", iy - r);
        attr("width", icon_size);
        attr("height", icon_size);
        attr("rx", icon_size * 0.18);
        svg_ += area.type == AreaType::elevator ? " fill=\"#2e7d32\"" : " fill=\"#6a4c93\"";
        svg_ += "/><path fill=\"none\" stroke=\"#ffffff\"";
        attr("stroke-width", std::max(1.0, icon_size / 10));
        svg_ += " stroke-linejoin=\"round\" d=\"";
        if (area.type == AreaType::elevator) {
            // ▲ over ▼: the usual lift sign.
            const double a = r * 0.55;
            svg_ += "M";
            append_number(svg_, ix - a);
            svg_ += ',';
            append_number(svg_, iy - 0.12 * r);
            svg_ += " L";
            append_number(svg_, ix);
            svg_ += ',';
            append_number(svg_, iy - 0.75 * r);
            svg_ += " L";
            append_number(svg_, ix + a);
            svg_ += ',';
            append_number(svg_, iy - 0.12 * r);
            svg_ += "Z M";
            append_number(svg_, ix - a);
            svg_ += ',';
            append_number(svg_, iy + 0.12 * r);
            svg_ += " L";
            append_number(svg_, ix);
            svg_ += ',';
            append_number(svg_, iy + 0.75 * r);
            svg_ += " L";
            append_number(svg_, ix + a);
            svg_ += ',';
            append_number(svg_, iy + 0.12 * r);
            svg_ += "Z\"/>";
        } else {
            // Three steps.
            const double s = r * 1.3 / 3;
            double x = ix - 0.65 * r, y = iy + 0.65 * r;
            svg_ += "M";
            append_number(svg_, x);
            svg_ += ',';
            append_number(svg_, y);
            for (int k = 0; k < 3; ++k) {
                y -= s;
                svg_ += " V";
                append_number(svg_, y);
                x += s;
                svg_ += " H";
                append_number(svg_, x);
            }
            svg_ += "\"/>";
        }
        svg_ += "</g>\n";
    }
    if (font > 0) {
        if (rotate) {
            std::string transform = " transform=\"rotate(-90 ";
            append_number(transform, cx);
            transform += ' ';
            append_number(transform, cy);
            transform += ")\"";
            text(cx, cy + 0.35 * font, name, font, "#262626", (transform + " stroke=\"#ffffff\" stroke-width=\"2.2\" "
                                                                            "stroke-opacity=\"0.8\" paint-order=\"stroke\"").c_str());
        } else {
            const double baseline = top + (icon_size > 0 ? icon_size + 2 : 0) + 0.8 * font;
            text(cx, baseline, name, font, "#262626",
                 " stroke=\"#ffffff\" stroke-width=\"2.2\" stroke-opacity=\"0.8\" paint-order=\"stroke\"");
        }
        ++stats_.labels;
    }
}

void Drawing::draw_passages(double level) {
    const double width = std::clamp(0.35 * scale_, 2.5, 6.0);
    svg_ += "<g class=\"passages\" stroke-linecap=\"round\" fill=\"none\">\n";
    for (const auto& passage : graph_.passages()) {
        if (!passage_drawn(passage, level)) continue;
        const auto kind = passage_kind(passage);
        svg_ += "<polyline class=\"";
        svg_ += passage_class(kind);
        svg_ += '"';
        attr("data-ref", passage.ref().str());
        svg_ += " points=\"";
        for (std::size_t i = 0; i < passage.points.size(); ++i) {
            if (i) svg_ += ' ';
            point(passage.points[i].x, passage.points[i].y);
        }
        svg_ += "\" stroke=\"";
        svg_ += passage_colour(kind);
        svg_ += '"';
        attr("stroke-width", width);
        if (kind == PassageKind::unresolved) svg_ += " stroke-dasharray=\"3 3\"";
        svg_ += "/>\n";
        ++stats_.passages;
    }
    svg_ += "</g>\n";
}

bool Drawing::place_label(double ax, double ay, double w, double h, double offset, Rect& where) {
    const Rect panel{panel_x_ + 2, panel_y_ + panel_header + 2, panel_x_ + panel_w_ - 2, panel_y_ + panel_h_ - 2};
    const Rect candidates[] = {
        {ax + offset, ay - h / 2, ax + offset + w, ay + h / 2},      // right
        {ax - offset - w, ay - h / 2, ax - offset, ay + h / 2},      // left
        {ax - w / 2, ay - offset - h, ax + w / 2, ay - offset},      // above
        {ax - w / 2, ay + offset, ax + w / 2, ay + offset + h},      // below
        {ax + offset, ay - offset - h, ax + offset + w, ay - offset},  // above right
        {ax + offset, ay + offset, ax + offset + w, ay + offset + h},  // below right
    };
    for (const auto& r : candidates) {
        if (r.x0 < panel.x0 || r.x1 > panel.x1 || r.y0 < panel.y0 || r.y1 > panel.y1) continue;
        if (std::any_of(placed_.begin(), placed_.end(), [&](const Rect& o) { return o.overlaps(r); })) continue;
        placed_.push_back(r);
        where = r;
        return true;
    }
    return false;
}

void Drawing::draw_diagnostics(double level) {
    if (!diagnostics_) return;
    struct Label {
        double x, y;
        std::string code;
        Severity severity;
    };
    std::vector<Label> labels;
    // Most severe last, so they are drawn on top.
    std::vector<const Diagnostic*> shown;
    for (const auto& d : *diagnostics_)
        if (diagnostic_shown(d, level)) shown.push_back(&d);
    std::stable_sort(shown.begin(), shown.end(),
                     [](const Diagnostic* a, const Diagnostic* b) { return int(a->severity) < int(b->severity); });
    svg_ += "<g class=\"diagnostics\">\n";
    for (const Diagnostic* d : shown) {
        const char* colour = severity_colour(d->severity);
        svg_ += "<g class=\"diagnostic ";
        svg_ += to_string(d->severity);
        svg_ += '"';
        attr("data-code", d->code);
        svg_ += ">\n<title>";
        svg_ += xml_safe(d->code + ": " + d->message, false);
        svg_ += "</title>\n";
        std::optional<std::array<double, 2>> anchor;
        if (d->location) anchor = std::array<double, 2>{d->location->x, d->location->y};
        bool has_point = false;
        for (const auto& shape : d->shapes) {
            if (shape.rings.empty() || shape.rings[0].empty()) continue;
            if (!anchor) anchor = shape.rings[0][0];
            switch (shape.kind) {
                case Shape::Kind::polygon:
                    svg_ += "<path fill-rule=\"evenodd\" fill=\"";
                    svg_ += colour;
                    svg_ += "\" fill-opacity=\"0.35\" stroke=\"";
                    svg_ += colour;
                    svg_ += "\" stroke-width=\"1.5\" d=\"";
                    for (const auto& ring : shape.rings) {
                        for (std::size_t i = 0; i < ring.size(); ++i) {
                            svg_ += i ? " " : "M";
                            point(ring[i][0], ring[i][1]);
                        }
                        svg_ += 'Z';
                    }
                    svg_ += "\"/>\n";
                    break;
                case Shape::Kind::line:
                    svg_ += "<polyline fill=\"none\" stroke=\"";
                    svg_ += colour;
                    svg_ += "\" stroke-width=\"4\" stroke-opacity=\"0.85\" stroke-linecap=\"round\" "
                            "stroke-dasharray=\"7 4\" points=\"";
                    for (std::size_t i = 0; i < shape.rings[0].size(); ++i) {
                        if (i) svg_ += ' ';
                        point(shape.rings[0][i][0], shape.rings[0][i][1]);
                    }
                    svg_ += "\"/>\n";
                    break;
                case Shape::Kind::point:
                    has_point = true;
                    svg_ += "<circle r=\"5\" fill=\"#ffffff\" fill-opacity=\"0.6\" stroke=\"";
                    svg_ += colour;
                    svg_ += "\" stroke-width=\"2.2\"";
                    attr("cx", px(shape.rings[0][0][0]));
                    attr("cy", py(shape.rings[0][0][1]));
                    svg_ += "/>\n";
                    break;
            }
        }
        if (!has_point && anchor && d->shapes.empty()) {
            svg_ += "<circle r=\"6\" fill=\"none\" stroke=\"";
            svg_ += colour;
            svg_ += "\" stroke-width=\"2.5\"";
            attr("cx", px((*anchor)[0]));
            attr("cy", py((*anchor)[1]));
            svg_ += "/>\n";
        }
        svg_ += "</g>\n";
        if (anchor) labels.push_back({px((*anchor)[0]), py((*anchor)[1]), d->code, d->severity});
        ++stats_.diagnostics;
    }
    svg_ += "</g>\n";
    // Codes next to their places, most severe first; a code that finds no free place is
    // left to the marker's tooltip and the legend.
    std::stable_sort(labels.begin(), labels.end(),
                     [](const Label& a, const Label& b) { return int(a.severity) > int(b.severity); });
    svg_ += "<g class=\"diagnostic-labels\">\n";
    constexpr double size = 9.5;
    // One label per code within a neighbourhood: a row of 20 dangling passages reads
    // better with a few labels than with 20 overlapping ones.
    std::vector<const Label*> written;
    constexpr double same_code_radius = 90;
    for (const auto& l : labels) {
        if (std::any_of(written.begin(), written.end(), [&](const Label* o) {
                return o->code == l.code && std::hypot(o->x - l.x, o->y - l.y) < same_code_radius;
            }))
            continue;
        Rect r{};
        if (!place_label(l.x, l.y, text_width(l.code, size) + 2, size * 1.25, 7, r)) continue;
        text((r.x0 + r.x1) / 2, r.y1 - 0.3 * size, l.code, size, severity_text_colour(l.severity),
             " font-weight=\"bold\" stroke=\"#ffffff\" stroke-width=\"2.5\" paint-order=\"stroke\"", "middle",
             "diagnostic-code");
        written.push_back(&l);
    }
    svg_ += "</g>\n";
}

void Drawing::draw_route(double level) {
    if (!route_ || route_->points.empty()) return;
    const auto& pts = route_->points;
    // Runs of consecutive points on this floor.
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t i = 0; i < pts.size();) {
        if (!on_floor(pts[i].level, level)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < pts.size() && on_floor(pts[j + 1].level, level)) ++j;
        runs.emplace_back(i, j);
        i = j + 1;
    }
    if (runs.empty()) return;
    svg_ += "<g class=\"route\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    const auto polyline = [&](std::size_t from, std::size_t to, const char* klass, const char* stroke, double width) {
        svg_ += "<polyline class=\"";
        svg_ += klass;
        svg_ += "\" stroke=\"";
        svg_ += stroke;
        svg_ += '"';
        attr("stroke-width", width);
        svg_ += " points=\"";
        for (std::size_t k = from; k <= to; ++k) {
            if (k != from) svg_ += ' ';
            point(pts[k].x, pts[k].y);
        }
        svg_ += "\"/>\n";
    };
    for (const auto& [from, to] : runs) polyline(from, to, "route-casing", "#ffffff", 9);
    for (const auto& [from, to] : runs) {
        polyline(from, to, "route", route_colour, 5);
        ++stats_.route_polylines;
        stats_.route_points += to - from + 1;
    }
    // Chevrons along the line show the direction: one every `spacing` pixels of the route.
    constexpr double spacing = 70, arm = 3.2;
    svg_ += "<path class=\"route-arrows\" stroke=\"#ffffff\" stroke-width=\"1.6\" d=\"";
    for (const auto& [from, to] : runs) {
        double next = spacing / 2;
        double walked = 0;
        for (std::size_t k = from; k < to; ++k) {
            const double x0 = px(pts[k].x), y0 = py(pts[k].y), x1 = px(pts[k + 1].x), y1 = py(pts[k + 1].y);
            const double length = std::hypot(x1 - x0, y1 - y0);
            if (length <= 0) continue;
            const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
            while (next <= walked + length) {
                const double t = next - walked;
                const double cx = x0 + ux * t, cy = y0 + uy * t;
                // "<" turned to point along (ux, uy): two arms behind the tip.
                svg_ += 'M';
                append_number(svg_, cx - arm * ux - arm * uy);
                svg_ += ',';
                append_number(svg_, cy - arm * uy + arm * ux);
                svg_ += " L";
                append_number(svg_, cx + arm * ux * 0.4);
                svg_ += ',';
                append_number(svg_, cy + arm * uy * 0.4);
                svg_ += " L";
                append_number(svg_, cx - arm * ux + arm * uy);
                svg_ += ',';
                append_number(svg_, cy - arm * uy - arm * ux);
                svg_ += ' ';
                next += spacing;
            }
            walked += length;
        }
    }
    svg_ += "\"/>\n</g>\n";

    // Markers: start, goal, where the route leaves to or arrives from another floor.
    struct Marker {
        std::size_t index;
        const char* colour;
        std::string label;
        const char* klass;
    };
    std::vector<Marker> markers;
    for (const auto& [from, to] : runs) {
        if (from > 0)
            markers.push_back({from, floor_change_colour, "from level " + model::level_to_string(pts[from - 1].level),
                               "floor-change"});
        if (to + 1 < pts.size())
            markers.push_back({to, floor_change_colour, "to level " + model::level_to_string(pts[to + 1].level),
                               "floor-change"});
    }
    if (on_floor(pts.front().level, level)) markers.push_back({0, start_colour, "start", "start"});
    if (on_floor(pts.back().level, level)) markers.push_back({pts.size() - 1, goal_colour, "goal", "goal"});
    svg_ += "<g class=\"route-markers\">\n";
    for (const auto& m : markers) {
        const double x = px(pts[m.index].x), y = py(pts[m.index].y);
        const bool change = std::string(m.klass) == "floor-change";
        svg_ += "<g class=\"";
        svg_ += m.klass;
        svg_ += "\">";
        if (change) {
            // A diamond: the route goes through the floor here.
            svg_ += "<path stroke=\"#ffffff\" stroke-width=\"2\" fill=\"";
            svg_ += m.colour;
            svg_ += "\" d=\"M";
            append_number(svg_, x);
            svg_ += ',';
            append_number(svg_, y - 9);
            svg_ += " l9,9 l-9,9 l-9,-9Z\"/>";
        } else {
            svg_ += "<circle r=\"8\" stroke=\"#ffffff\" stroke-width=\"2.5\" fill=\"";
            svg_ += m.colour;
            svg_ += '"';
            attr("cx", x);
            attr("cy", y);
            svg_ += "/>";
        }
        svg_ += "</g>\n";
        placed_.push_back({x - 9, y - 9, x + 9, y + 9});
    }
    constexpr double size = 11.5;
    for (const auto& m : markers) {
        const double x = px(pts[m.index].x), y = py(pts[m.index].y);
        Rect r{};
        if (!place_label(x, y, text_width(m.label, size) + 8, size * 1.5, 11, r)) continue;
        // A white plate: the label sits on the route or on walls more often than not.
        svg_ += "<rect class=\"route-label-plate\" fill=\"#ffffff\" fill-opacity=\"0.88\" rx=\"3\"";
        svg_ += " stroke=\"";
        svg_ += m.colour;
        svg_ += "\" stroke-width=\"1\"";
        attr("x", r.x0);
        attr("y", r.y0);
        attr("width", r.x1 - r.x0);
        attr("height", r.y1 - r.y0);
        svg_ += "/>\n";
        text((r.x0 + r.x1) / 2, r.y1 - 0.42 * size, m.label, size, m.colour, " font-weight=\"bold\"", "middle",
             "route-label");
    }
    svg_ += "</g>\n";
}

void Drawing::draw_north_arrow() {
    const double x = panel_x_ + panel_w_ - 16, y = panel_y_ + panel_header / 2 + 1;
    svg_ += "<g class=\"north\"><path fill=\"#555555\" d=\"M";
    append_number(svg_, x);
    svg_ += ',';
    append_number(svg_, y - 8);
    svg_ += " l5,13 l-5,-3 l-5,3Z\"/>";
    text(x - 10, y + 5, "N", 11, "#555555", " font-weight=\"bold\"", "end", "north-label");
    svg_ += "</g>\n";
}

void Drawing::draw_panel(const Panel& panel) {
    panel_x_ = panel.x;
    panel_y_ = panel.y;
    placed_.clear();
    svg_ += "<g class=\"floor\"";
    attr("data-level", unlevelled_ ? std::string() : model::level_to_string(panel.level));
    svg_ += ">\n<rect class=\"panel\" fill=\"#fcfcfa\" stroke=\"#c8c8c8\" rx=\"6\"";
    attr("x", panel.x);
    attr("y", panel.y);
    attr("width", panel_w_);
    attr("height", panel_h_);
    svg_ += "/>\n";
    std::size_t count = 0;
    for (auto index : areas_for(panel.level)) count += area_drawn(graph_.area(index), panel.level);
    const std::string heading = unlevelled_ ? "All areas (no levels)" : "Level " + model::level_to_string(panel.level);
    text(panel.x + 12, panel.y + 18, heading, 14, "#222222", " font-weight=\"bold\"", "start", "panel-title");
    text(panel.x + 22 + text_width(heading, 14) * 0.95, panel.y + 18, std::to_string(count) + " areas", 11, "#777777", "", "start", "panel-note");
    draw_north_arrow();
    svg_ += "<g clip-path=\"url(#osmag-clip-";
    svg_ += std::to_string(std::size_t(std::find(levels_.begin(), levels_.end(), panel.level) - levels_.begin()));
    svg_ += ")\">\n";
    std::vector<model::AreaIndex> labelled;
    draw_areas(panel.level, labelled);
    draw_passages(panel.level);
    svg_ += "<g class=\"labels\">\n";
    for (auto index : labelled) draw_area_label(graph_.area(index));
    svg_ += "</g>\n";
    draw_route(panel.level);
    draw_diagnostics(panel.level);
    svg_ += "</g>\n</g>\n";
}

void Drawing::draw_legend(double top) {
    const int cols = std::max(1, int((width_ - 2 * margin) / legend_cell));
    const double left = margin + std::max(0.0, (width_ - 2 * margin - cols * legend_cell) / 2);
    svg_ += "<g class=\"legend\">\n";
    // The scale bar first: the longest round length up to 150 px.
    {
        const double x = left, y = top + legend_top - 4;
        double metres = 1;
        for (double candidate : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0})
            if (candidate * scale_ <= 150) metres = candidate;
        const double len = metres * scale_;
        svg_ += "<g class=\"scale-bar\">";
        for (int k = 0; k < 4; ++k) {
            svg_ += "<rect height=\"5\" stroke=\"#333333\" stroke-width=\"0.8\"";
            attr("x", x + k * len / 4);
            attr("y", y);
            attr("width", len / 4);
            svg_ += k % 2 ? " fill=\"#ffffff\"/>" : " fill=\"#333333\"/>";
        }
        std::string label = model::level_to_string(metres) + " m";
        text(x + len + 6, y + 6, label, 11, "#333333", "", "start", "scale-label");
        svg_ += "</g>\n";
    }
    for (std::size_t k = 0; k < legend_.size(); ++k) {
        const std::size_t cell = k + 1;
        const double x = left + double(cell % cols) * legend_cell;
        const double y = top + legend_top + double(cell / cols) * legend_row - legend_row / 2 + 2;
        const auto& item = legend_[k];
        switch (item.swatch) {
            case LegendItem::Swatch::fill:
                svg_ += "<rect width=\"22\" height=\"12\"";
                attr("x", x);
                attr("y", y - 6);
                svg_ += " fill=\"" + item.colour + "\" stroke=\"" + item.stroke + "\" stroke-width=\"1.2\"";
                svg_ += "/>\n";
                break;
            case LegendItem::Swatch::line:
            case LegendItem::Swatch::dashed_line:
                svg_ += "<line stroke-linecap=\"round\" stroke-width=\"4\"";
                attr("x1", x + 2);
                attr("y1", y);
                attr("x2", x + 20);
                attr("y2", y);
                svg_ += " stroke=\"" + item.colour + "\"";
                if (item.swatch == LegendItem::Swatch::dashed_line) svg_ += " stroke-dasharray=\"3 3\"";
                svg_ += "/>\n";
                break;
            case LegendItem::Swatch::circle:
                svg_ += "<circle r=\"6\" stroke=\"#ffffff\" stroke-width=\"1.5\"";
                attr("cx", x + 11);
                attr("cy", y);
                svg_ += " fill=\"" + item.colour + "\"/>\n";
                break;
            case LegendItem::Swatch::diamond:
                svg_ += "<path stroke=\"#ffffff\" stroke-width=\"1.5\" fill=\"" + item.colour + "\" d=\"M";
                append_number(svg_, x + 11);
                svg_ += ',';
                append_number(svg_, y - 7);
                svg_ += " l7,7 l-7,7 l-7,-7Z\"/>\n";
                break;
            case LegendItem::Swatch::ring:
                svg_ += "<circle r=\"5\" fill=\"#ffffff\" stroke-width=\"2.2\"";
                attr("cx", x + 11);
                attr("cy", y);
                svg_ += " stroke=\"" + item.colour + "\"/>\n";
                break;
        }
        text(x + 30, y + 4, item.label, 11, "#333333", "", "start", "legend-label");
    }
    svg_ += "</g>\n";
}

Picture Drawing::draw() {
    choose_levels();
    measure();
    // Legend entries depend on what is drawn; a dry count of what each panel holds, using
    // the same predicates as the drawing itself.
    std::set<AreaType> types;
    std::set<PassageKind> kinds;
    std::map<std::string, std::pair<Severity, std::size_t>> codes;
    bool walls = false;
    for (double level : levels_) {
        for (auto index : areas_for(level)) {
            const auto& area = graph_.area(index);
            if (!area_drawn(area, level)) continue;
            types.insert(area.type);
            walls = walls || area.type != AreaType::structure;
        }
        for (const auto& passage : graph_.passages())
            if (passage_drawn(passage, level)) kinds.insert(passage_kind(passage));
        if (diagnostics_) {
            for (const auto& d : *diagnostics_) {
                if (!diagnostic_shown(d, level)) continue;
                auto& c = codes[d.code];
                c.first = std::max(c.first, d.severity);
                ++c.second;
            }
        }
    }
    for (auto type : {AreaType::structure, AreaType::room, AreaType::corridor, AreaType::inner, AreaType::stairs,
                      AreaType::elevator, AreaType::unknown}) {
        if (!types.count(type)) continue;
        const auto style = area_style(type);
        legend_.push_back({LegendItem::Swatch::fill, type == AreaType::stairs ? stairs_base : style.fill, style.legend,
                           type == AreaType::structure ? structure_stroke : wall_colour});
    }
    if (walls) legend_.push_back({LegendItem::Swatch::line, wall_colour, "wall (area boundary)", ""});
    if (kinds.count(PassageKind::door))
        legend_.push_back({LegendItem::Swatch::line, passage_colour(PassageKind::door), "passage (door, opening)", ""});
    if (kinds.count(PassageKind::vertical))
        legend_.push_back({LegendItem::Swatch::line, passage_colour(PassageKind::vertical), "passage to another floor", ""});
    if (kinds.count(PassageKind::unresolved))
        legend_.push_back({LegendItem::Swatch::dashed_line, passage_colour(PassageKind::unresolved),
                           "passage with an unresolved end", ""});
    if (route_ && !route_->points.empty()) {
        std::string label = "route";
        if (route_->length_m > 0) {
            std::string length;
            append_number(length, std::round(route_->length_m * 10) / 10);
            label += " (" + length + " m)";
        }
        legend_.push_back({LegendItem::Swatch::line, route_colour, label, ""});
        legend_.push_back({LegendItem::Swatch::circle, start_colour, "start", ""});
        legend_.push_back({LegendItem::Swatch::circle, goal_colour, "goal", ""});
        bool changes = false;
        for (std::size_t i = 1; i < route_->points.size(); ++i)
            changes = changes || route_->points[i].level != route_->points[i - 1].level;
        if (changes) legend_.push_back({LegendItem::Swatch::diamond, floor_change_colour, "route changes floor", ""});
    }
    // Codes by severity (errors first), then by name.
    std::vector<std::pair<std::string, std::pair<Severity, std::size_t>>> sorted(codes.begin(), codes.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return int(a.second.first) > int(b.second.first); });
    for (const auto& [code, info] : sorted)
        legend_.push_back({LegendItem::Swatch::ring, severity_colour(info.first),
                           code + " \u00d7" + std::to_string(info.second), ""});

    layout();
    svg_.reserve(1 << 20);
    svg_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"";
    attr("width", double(width_));
    attr("height", double(height_));
    svg_ += " viewBox=\"0 0 " + std::to_string(width_) + ' ' + std::to_string(height_) + "\"";
    svg_ += " font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\">\n";
    svg_ += "<title>";
    svg_ += xml_safe(options_.title.empty() ? std::string("osmAG map") : options_.title, false);
    svg_ += "</title>\n";
    defs();
    svg_ += "<rect class=\"background\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    if (!options_.title.empty())
        text(margin, margin + 18, options_.title, 17, "#1a1a1a", " font-weight=\"bold\"", "start", "title");
    for (std::size_t k = 0; k < levels_.size(); ++k) {
        Panel panel{levels_[k], panels_x_ + double(k % cols_) * (panel_w_ + gap),
                    panels_y_ + double(k / cols_) * (panel_h_ + gap)};
        draw_panel(panel);
    }
    stats_.panels = levels_.size();
    if (options_.legend) draw_legend(height_ - margin - legend_h_);
    svg_ += "</svg>\n";
    return Picture{std::move(svg_), width_, height_, stats_};
}

}  // namespace

Picture render_svg(const model::AreaGraph& graph, const PictureOptions& options, const Route* route,
                   const Diagnostics* diagnostics) {
    Drawing drawing(graph, options, route, diagnostics);
    return drawing.draw();
}

}  // namespace osmag::render
