#include "io/fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "io/parameters.hpp"
#include "io/text.hpp"

namespace myodyn::io {

int field_width(int width, FieldFormat format) {
    switch (format) {
        case FieldFormat::small: return width;
        case FieldFormat::i10: return width == 8 ? 10 : width;
        case FieldFormat::long_format: return std::max(width, 20);
    }
    return width;
}

Fields::Fields(const Deck& deck, const KeywordBlock& kw, const Card& card,
               std::initializer_list<FieldSpec> specs)
    : deck_(deck), kw_(kw), card_(card) {
    std::vector<int> widths;
    for (const auto& s : specs) {
        names_.emplace_back(s.name);
        widths.push_back(s.width);
    }
    split(widths);
}

Fields::Fields(const Deck& deck, const KeywordBlock& kw, const Card& card,
               std::initializer_list<const char*> names, int width)
    : deck_(deck), kw_(kw), card_(card) {
    for (const char* n : names) names_.emplace_back(n);
    split(std::vector<int>(names_.size(), width));
}

// Comma-separated fields of a free-format card, trimmed; empty = default.
static std::vector<std::string> split_commas(const std::string& t) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= t.size()) {
        std::size_t comma = t.find(',', start);
        if (comma == std::string::npos) comma = t.size();
        out.push_back(trim(std::string_view(t).substr(start, comma - start)));
        start = comma + 1;
    }
    return out;
}

void Fields::split(const std::vector<int>& widths) {
    const std::string& t = card_.text;
    values_.assign(widths.size(), std::string());
    if (t.find(',') != std::string::npos) {
        // Free format: fields in order, columns ignored.
        const auto tokens = split_commas(t);
        for (std::size_t i = 0; i < tokens.size(); ++i) {
            if (i < widths.size()) {
                values_[i] = tokens[i];
            } else if (!tokens[i].empty()) {
                throw InputError(deck_.loc(card_), kw_.name, "",
                                 fmt::format("more than {} fields on a free-format card (extra "
                                             "value '{}' in position {})",
                                             widths.size(), tokens[i], i + 1));
            }
        }
    } else {
        std::size_t col = 0;
        for (std::size_t i = 0; i < widths.size() && col < t.size(); ++i) {
            const auto w = static_cast<std::size_t>(field_width(widths[i], kw_.format));
            values_[i] = trim(std::string_view(t).substr(col, w));  // no temporary: 16-wide fields pass SSO
            col += w;
        }
        check_spill(widths);
    }
    for (std::size_t i = 0; i < values_.size(); ++i)
        substitute_parameter(deck_, card_, kw_.name, names_[i], values_[i]);
}

// A value spilling past its field: LS-DYNA reads only the field's columns, and so does myodyn;
// the rest of the text is read as (part of) the next field. Two fields that merely touch are
// legal (machine-written decks fill I8 fields completely), so a run of characters crossing a
// field boundary is reported only when the next field's text does not reach that field's last
// column, i.e. when the next field is not a right-justified value of its own, and only when the
// characters on both sides of the boundary belong to a number. A warning, not an error: the card
// is read as LS-DYNA reads it.
void Fields::check_spill(const std::vector<int>& widths) const {
    const std::string& t = card_.text;
    auto is_blank = [](char c) { return c == ' ' || c == '\t'; };
    std::size_t col = 0;
    for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
        const auto w = static_cast<std::size_t>(field_width(widths[i], kw_.format));
        const auto w2 = static_cast<std::size_t>(field_width(widths[i + 1], kw_.format));
        const std::size_t end = col + w;  // first column of the next field
        if (end >= t.size()) return;
        // Only a number can spill: a heading that touches an id field ("1TrueGrid...") is text.
        auto numeric = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
                                           c == 'd' || c == 'D' || c == '+' || c == '-'; };
        if (numeric(t[end - 1]) && numeric(t[end])) {
            const std::string next = t.substr(end, w2);
            std::size_t last = next.size();
            while (last > 0 && is_blank(next[last - 1])) --last;
            if (last < w2) {
                std::size_t b = end, e = end;  // the run of characters, from the field's start
                while (b > col && !is_blank(t[b - 1])) --b;
                while (e < t.size() && !is_blank(t[e])) ++e;
                const int n = deck_.spill_warnings++;
                if (n < 20) {
                    deck_.warnings.push_back(fmt::format(
                        "{}:{}: *{}: field {}: '{}' spills past its {} columns ({}-{}); as in LS-DYNA only "
                        "'{}' is read for {}, the rest belongs to field {}",
                        deck_.loc(card_).file, card_.line, kw_.name, names_[i], t.substr(b, e - b), w, col + 1, end,
                        trim(t.substr(col, w)), names_[i], names_[i + 1]));
                } else if (n == 20) {
                    deck_.warnings.push_back("further values spilling past their fields are not listed");
                }
            }
        }
        col = end;
    }
}

bool Fields::blank(std::size_t i) const { return i >= values_.size() || values_[i].empty(); }

void Fields::fail(std::size_t i, const std::string& message) const {
    const std::string name = i < names_.size() ? names_[i] : std::string();
    throw InputError(deck_.loc(card_), kw_.name, name, message);
}

real_t Fields::real(std::size_t i, real_t fallback) const {
    if (blank(i)) return fallback;
    const auto r = parse_real(values_[i]);
    if (!r) fail(i, fmt::format("'{}' is not a number", values_[i]));
    return *r;
}

id_t Fields::integer(std::size_t i, id_t fallback) const {
    if (blank(i)) return fallback;
    const auto r = parse_integer(values_[i]);
    if (!r) fail(i, fmt::format("'{}' is not an integer", values_[i]));
    return *r;
}

std::string Fields::text(std::size_t i) const { return blank(i) ? std::string() : values_[i]; }

real_t Fields::required_real(std::size_t i) const {
    if (blank(i)) fail(i, "required value is missing");
    return real(i);
}

id_t Fields::required_integer(std::size_t i) const {
    if (blank(i)) fail(i, "required value is missing");
    return integer(i);
}

id_t Fields::id(std::size_t i, IdKind kind, id_t fallback) const {
    if (blank(i)) return fallback;
    return offset_id(deck_, kw_, integer(i), kind);
}

id_t Fields::required_id(std::size_t i, IdKind kind) const {
    if (blank(i)) fail(i, "required value is missing");
    return id(i, kind);
}

real_t Fields::quantity(std::size_t i, Dim d, real_t fallback) const {
    if (blank(i)) return fallback;
    const IncludeTransform* t = deck_.transform_of(kw_);
    return t == nullptr ? real(i) : real(i) * t->factor(d);
}

real_t Fields::required_quantity(std::size_t i, Dim d) const {
    if (blank(i)) fail(i, "required value is missing");
    return quantity(i, d);
}

real_t Fields::curve_or_value(std::size_t i, real_t fallback) const {
    const real_t v = real(i, fallback);
    if (blank(i) || !(v < 0)) return v;
    const IncludeTransform* t = deck_.transform_of(kw_);
    if (t == nullptr || t->offset(IdKind::curve) == 0) return v;
    if (std::trunc(v) != v) fail(i, fmt::format("'{}': a negative value is a curve id and must be an integer", values_[i]));
    return v - static_cast<real_t>(t->offset(IdKind::curve));
}

Vec3 Fields::position(std::size_t first) const {
    const Vec3 x{real(first), real(first + 1), real(first + 2)};
    const IncludeTransform* t = deck_.transform_of(kw_);
    return t == nullptr ? x : t->map.point(x);
}

Vec3 Fields::direction(std::size_t first, Dim d) const {
    const Vec3 v{real(first), real(first + 1), real(first + 2)};
    const IncludeTransform* t = deck_.transform_of(kw_);
    if (t == nullptr) return v;
    Vec3 r = t->rotation.direction(v);
    const real_t f = t->factor(d);
    for (auto& c : r) c *= f;
    return r;
}

id_t offset_id(const Deck& deck, const KeywordBlock& kw, id_t id, IdKind kind) {
    const IncludeTransform* t = deck.transform_of(kw);
    return t == nullptr ? id : t->apply(id, kind);
}

std::vector<id_t> read_id_list(const Deck& deck, const KeywordBlock& kw, const Card& card,
                               int per_line, int width, const char* name, IdKind kind) {
    std::vector<id_t> ids;
    const std::string& t = card.text;
    std::vector<std::string> tokens;
    if (t.find(',') != std::string::npos) {
        tokens = split_commas(t);
    } else {
        const auto w = static_cast<std::size_t>(field_width(width, kw.format));
        for (std::size_t col = 0; col < t.size() && tokens.size() < static_cast<std::size_t>(per_line); col += w)
            tokens.push_back(trim(t.substr(col, w)));
    }
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string field = fmt::format("{}{}", name, i + 1);
        substitute_parameter(deck, card, kw.name, field, tokens[i]);
        if (tokens[i].empty()) continue;
        const auto v = parse_integer(tokens[i]);
        if (!v) throw InputError(deck.loc(card), kw.name, field, fmt::format("'{}' is not an integer", tokens[i]));
        if (*v != 0) ids.push_back(offset_id(deck, kw, *v, kind));
    }
    return ids;
}

}  // namespace myodyn::io
