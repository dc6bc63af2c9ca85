#include "io/material_keywords.hpp"

#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "io/fields.hpp"
#include "io/text.hpp"

namespace myodyn::io::detail {

namespace {

// Card `i` after the optional title; a missing card is an error naming what it must hold.
const Card& card_at(const Deck& deck, const KeywordBlock& kw, bool titled, std::size_t i, const char* what) {
    const std::size_t k = (titled ? 1 : 0) + i;
    const Card* c = kw.fixed_card(k);
    if (c == nullptr) throw InputError(deck.loc(kw), kw.name, "", fmt::format("missing card {}: {}", i + 1, what));
    return *c;
}

// A parameter error: a value outside its range is an input error; an option the law does not
// support is reported as unsupported (by keyword and field) and the material is left out, its id
// noted so that parts using it are reported as unsupported rather than dangling.
// Returns true when the material must be skipped.
bool reject(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, const Card& card, id_t mid,
            const std::string& field, const std::string& message) {
    if (message.find("not supported") != std::string::npos) {
        raw.report_unsupported(fmt::format("*{} {} ({})", kw.name, field, message), deck.loc(card));
        raw.unsupported_materials[mid] = "*" + kw.name;
        const bool titled = kw.name.size() > 6 && kw.name.compare(kw.name.size() - 6, 6, "_TITLE") == 0;
        keep_unread_block(raw, deck, kw, titled ? 1 : 0, mid, true);
        return true;
    }
    throw InputError(deck.loc(card), kw.name, field, message);
}

// GI BETAI lines (Prony series) from card index `first` (after the title) to the end.
void read_prony(const Deck& deck, const KeywordBlock& kw, bool titled, std::size_t first, material::PronyParameters& p) {
    for (std::size_t k = (titled ? 1 : 0) + first; k < kw.cards.size(); ++k) {
        if (trim(kw.cards[k].text).empty()) continue;
        Fields f(deck, kw, kw.cards[k], {"GI", "BETAI", "VFLAG"});
        if (p.n_terms >= material::k_max_prony_terms)
            f.fail(0, fmt::format("at most {} Prony lines are supported", material::k_max_prony_terms));
        p.gi[p.n_terms] = f.quantity(0, dim::stress);
        p.betai[p.n_terms] = f.quantity(1, dim::rate);
        if (p.n_terms == 0) p.vflag = static_cast<int>(f.integer(2, 0));
        ++p.n_terms;
    }
}

}  // namespace

void read_mat_ogden(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO PR N NV G SIGF REF");
    Fields f(deck, kw, c1, {"MID", "RO", "PR", "N", "NV", "G", "SIGF", "REF"});
    material::OgdenParameters p;
    const id_t mid = f.required_id(0, IdKind::material);
    p.ro = f.required_quantity(1, dim::density);
    p.pr = f.real(2);
    p.n = static_cast<int>(f.integer(3, 0));
    p.nv = static_cast<int>(f.integer(4, 6));
    p.g = f.quantity(5, dim::stress);
    p.sigf = f.quantity(6, dim::stress);
    p.ref = f.real(7);
    if (p.n < 0 || p.n > material::k_max_ogden_terms)
        f.fail(3, fmt::format("N must be 0 (pairs given) or 1..{} (pairs fitted to LCID1), got {}",
                              material::k_max_ogden_terms, p.n));
    std::size_t next = 1;
    if (p.pr < 0) ++next;  // card 2 (TBHYS ...) only when PR < 0
    if (p.pr < 0) {
        Fields c2(deck, kw, card_at(deck, kw, titled, 1, "TBHYS LCBI LCPL WBI WPL D1 D2 D3"),
                  {"TBHYS", "LCBI", "LCPL", "WBI", "WPL", "D1", "D2", "D3"});
        p.tbhys = c2.real(0);
        p.lcbi = c2.real(1);
        p.lcpl = c2.real(2);
        p.wbi = c2.real(3);
        p.wpl = c2.real(4);
        p.d1 = c2.real(5);
        p.d2 = c2.real(6);
        p.d3 = c2.real(7);
    }
    if (p.n > 0) {  // card 3a: the test data the pairs are fitted to (by the resolver, once curves are known)
        const Card& c3 = card_at(deck, kw, titled, next, "SGL SW ST LCID1 DATA LCID2 BSTART TRAMP");
        Fields t(deck, kw, c3, {"SGL", "SW", "ST", "LCID1", "DATA", "LCID2", "BSTART", "TRAMP"});
        p.sgl = t.quantity(0, dim::length);
        p.sw = t.quantity(1, dim::length);
        p.st = t.quantity(2, dim::length);
        p.lcid1 = t.id(3, IdKind::curve, 0);
        p.data = static_cast<int>(t.integer(4, 1));
        p.lcid2 = t.id(5, IdKind::curve, 0);
        p.bstart = t.real(6);
        p.tramp = t.real(7);
        read_prony(deck, kw, titled, next + 1, p.prony);
        if (const auto err = p.validate())
            if (reject(raw, deck, kw, err->field == "SGL" || err->field == "SW" || err->field == "ST" ||
                                              err->field == "LCID1" || err->field == "DATA" || err->field == "LCID2"
                                          ? c3
                                          : c1,
                       mid, err->field, err->message))
                return;
        raw.curve_materials.push_back(
            CurveMaterial{raw.materials.size(), p, p.lcid1, deck.loc(c3), "*" + kw.name, "LCID1"});
        raw.materials.push_back(Material{mid, "MAT_OGDEN_RUBBER", deck.loc(c1), {}});
        return;
    }
    Fields mu(deck, kw, card_at(deck, kw, titled, next, "MU1 ... MU8"),
              {"MU1", "MU2", "MU3", "MU4", "MU5", "MU6", "MU7", "MU8"});
    Fields al(deck, kw, card_at(deck, kw, titled, next + 1, "ALPHA1 ... ALPHA8"),
              {"ALPHA1", "ALPHA2", "ALPHA3", "ALPHA4", "ALPHA5", "ALPHA6", "ALPHA7", "ALPHA8"});
    for (std::size_t i = 0; i < 8; ++i) {
        p.mu[i] = mu.quantity(i, dim::stress);
        p.alpha[i] = al.real(i);
    }
    read_prony(deck, kw, titled, next + 2, p.prony);
    if (const auto err = p.validate())
        if (reject(raw, deck, kw, c1, mid, err->field, err->message)) return;
    raw.materials.push_back(Material{mid, "MAT_OGDEN_RUBBER", deck.loc(c1), material::Ogden::from(p)});
}

void read_mat_hyperelastic_rubber(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO PR N NV G SIGF REF");
    Fields f(deck, kw, c1, {"MID", "RO", "PR", "N", "NV", "G", "SIGF", "REF"});
    material::HyperelasticRubberParameters p;
    const id_t mid = f.required_id(0, IdKind::material);
    p.ro = f.required_quantity(1, dim::density);
    p.pr = f.real(2);
    p.n = static_cast<int>(f.integer(3, 0));
    p.nv = static_cast<int>(f.integer(4, 6));
    p.g = f.quantity(5, dim::stress);
    p.sigf = f.quantity(6, dim::stress);
    p.ref = f.real(7);
    if (p.n != 0) {
        raw.report_unsupported("*MAT_HYPERELASTIC_RUBBER N > 0 (fit from test data)", f.loc());
        return;
    }
    const std::size_t next = p.pr < 0 ? 2 : 1;
    Fields c(deck, kw, card_at(deck, kw, titled, next, "C10 C01 C11 C20 C02 C30 THERML"),
             {"C10", "C01", "C11", "C20", "C02", "C30", "THERML"});
    p.c10 = c.quantity(0, dim::stress);
    p.c01 = c.quantity(1, dim::stress);
    p.c11 = c.quantity(2, dim::stress);
    p.c20 = c.quantity(3, dim::stress);
    p.c02 = c.quantity(4, dim::stress);
    p.c30 = c.quantity(5, dim::stress);
    p.therml = c.real(6);
    read_prony(deck, kw, titled, next + 1, p.prony);
    if (const auto err = p.validate())
        if (reject(raw, deck, kw, c1, mid, err->field, err->message)) return;
    raw.materials.push_back(Material{mid, "MAT_HYPERELASTIC_RUBBER", deck.loc(c1), material::HyperelasticRubber::from(p)});
}

void read_mat_mooney_rivlin(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO PR A B REF");
    Fields f(deck, kw, c1, {"MID", "RO", "PR", "A", "B", "REF"});
    material::MooneyRivlinParameters p;
    const id_t mid = f.required_id(0, IdKind::material);
    p.ro = f.required_quantity(1, dim::density);
    p.pr = f.real(2);
    p.a = f.quantity(3, dim::stress);
    p.b = f.quantity(4, dim::stress);
    p.ref = f.real(5);
    const std::size_t k2 = (titled ? 1 : 0) + 1;
    if (k2 < kw.cards.size()) {
        Fields c2(deck, kw, kw.cards[k2], {"SGL", "SW", "ST", "LCID"});
        p.sgl = c2.real(0);
        p.sw = c2.real(1);
        p.st = c2.real(2);
        p.lcid = c2.id(3, IdKind::curve, 0);
        if (p.lcid != 0) {
            raw.report_unsupported("*MAT_MOONEY-RIVLIN_RUBBER LCID (fit from a force curve)", c2.loc());
            return;
        }
    }
    if (const auto err = p.validate())
        if (reject(raw, deck, kw, c1, mid, err->field, err->message)) return;
    raw.materials.push_back(Material{mid, "MAT_MOONEY-RIVLIN_RUBBER", deck.loc(c1), material::MooneyRivlin::from(p)});
}

void read_mat_muscle(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO SNO SRM PIS SSM CER DMP");
    Fields f(deck, kw, c1, {"MID", "RO", "SNO", "SRM", "PIS", "SSM", "CER", "DMP"});
    MuscleMaterial mm;
    material::Mat156Params& p = mm.params;
    const id_t mid = f.required_id(0, IdKind::material);
    p.ro = f.required_quantity(1, dim::density);
    p.sno = f.real(2, 1.0);
    p.srm = f.quantity(3, dim::rate);
    p.pis = f.required_quantity(4, dim::stress);
    p.ssm = f.real(5);
    p.cer = f.real(6);
    p.dmp = f.quantity(7, dim::viscosity);
    const Card& c2 = card_at(deck, kw, titled, 1, "ALM SFR SVS SVR SSP");
    Fields g(deck, kw, c2, {"ALM", "SFR", "SVS", "SVR", "SSP"});
    // Negative values are curve ids (-LCID): they take the include's curve id offset.
    p.alm = g.curve_or_value(0);
    p.sfr = g.curve_or_value(1);
    p.svs = g.curve_or_value(2);
    p.svr = g.curve_or_value(3);
    p.ssp = g.curve_or_value(4);
    if (const auto err = p.validate()) {
        const bool card2 = err->field == "ALM" || err->field == "SFR" || err->field == "SVS" || err->field == "SVR" ||
                           err->field == "SSP";
        if (reject(raw, deck, kw, card2 ? c2 : c1, mid, err->field, err->message)) return;
    }
    // Curve ids for now; resolve_material_curves turns them into indices.
    auto id_or_none = [](real_t field) {
        const id_t id = material::Mat156Params::curve_id(field);
        return id == 0 ? k_no_index : static_cast<index_t>(id);
    };
    mm.alm_curve = id_or_none(p.alm);
    mm.sfr_curve = id_or_none(p.sfr);
    mm.svs_curve = id_or_none(p.svs);
    mm.svr_curve = id_or_none(p.svr);
    mm.ssp_curve = id_or_none(p.ssp);
    raw.materials.push_back(Material{mid, "MAT_MUSCLE", deck.loc(c1), mm});
}

void read_mat_rigid(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO E PR N COUPLE M ALIAS");
    Fields f(deck, kw, c1, {"MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"});
    RigidMaterial r;
    const id_t mid = f.required_id(0, IdKind::material);
    r.density = f.required_quantity(1, dim::density);
    r.young = f.required_quantity(2, dim::stress);
    r.poisson = f.real(3);
    if (!(r.density > 0)) f.fail(1, fmt::format("density must be positive, got {}", r.density));
    if (!(r.young > 0)) f.fail(2, fmt::format("Young's modulus (used for contact stiffness) must be positive, got {}", r.young));
    const std::size_t k2 = (titled ? 1 : 0) + 1;
    if (k2 < kw.cards.size()) {
        Fields g(deck, kw, kw.cards[k2], {"CMO", "CON1", "CON2"});
        r.cmo = static_cast<int>(g.integer(0, 0));
        r.con1 = static_cast<int>(g.integer(1, 0));
        r.con2 = static_cast<int>(g.integer(2, 0));
        if (r.cmo != 0 && r.cmo != 1) g.fail(0, fmt::format("CMO {} is not supported (0 or 1)", r.cmo));
        if (r.con1 < 0 || r.con1 > 7) g.fail(1, fmt::format("constraint code {} is not in 0..7", r.con1));
        if (r.con2 < 0 || r.con2 > 7) g.fail(2, fmt::format("constraint code {} is not in 0..7", r.con2));
    }
    raw.materials.push_back(Material{mid, "MAT_RIGID", deck.loc(c1), r});
}

void read_mat_simplified_rubber(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const Card& c1 = card_at(deck, kw, titled, 0, "MID RO KM MU G SIGF REF PRTEN");
    Fields f(deck, kw, c1, {"MID", "RO", "KM", "MU", "G", "SIGF", "REF", "PRTEN"});
    material::SimplifiedRubberParameters p;
    const id_t mid = f.required_id(0, IdKind::material);
    p.ro = f.required_quantity(1, dim::density);
    p.km = f.required_quantity(2, dim::stress);
    p.mu = f.real(3, 0.1);
    p.g = f.quantity(4, dim::stress);
    p.sigf = f.quantity(5, dim::stress);
    p.ref = f.real(6);
    p.prten = f.real(7);
    const Card& c2 = card_at(deck, kw, titled, 1, "SGL SW ST LC/TBID TENSION RTYPE AVGOPT PR");
    Fields g(deck, kw, c2, {"SGL", "SW", "ST", "LC/TBID", "TENSION", "RTYPE", "AVGOPT", "PR"});
    p.sgl = g.quantity(0, dim::length);
    p.sw = g.quantity(1, dim::length);
    p.st = g.quantity(2, dim::length);
    p.lc_tbid = g.id(3, IdKind::curve, 0);
    p.tension = g.real(4, -1);
    p.rtype = g.real(5);
    p.avgopt = g.real(6);
    p.pr = g.real(7);
    const std::size_t k3 = (titled ? 1 : 0) + 2;
    const Card* c3 = k3 < kw.cards.size() ? &kw.cards[k3] : nullptr;
    if (c3 != nullptr) {
        Fields h(deck, kw, *c3, {"LCUNLD", "HU", "SHAPE", "STOL", "VISCO", "HISOUT"});
        p.lcunld = h.id(0, IdKind::curve, 0);
        p.hu = h.real(1, 1);
        p.shape = h.real(2);
        p.stol = h.real(3);
        p.visco = h.real(4);
        p.hisout = h.real(5);
        if (p.visco == 1) read_prony(deck, kw, titled, 3, p.prony);
    }
    if (const auto err = p.validate()) {
        const std::string& fd = err->field;
        const bool on2 = fd == "SGL" || fd == "SW" || fd == "ST" || fd == "LC/TBID" || fd == "PR";
        const bool on3 = fd == "LCUNLD" || fd == "HU" || fd == "VISCO";
        if (reject(raw, deck, kw, on2 ? c2 : (on3 && c3 != nullptr ? *c3 : c1), mid, fd, err->message)) return;
    }
    raw.curve_materials.push_back(CurveMaterial{raw.materials.size(), p, p.lc_tbid, deck.loc(c2), "*" + kw.name, "LC/TBID"});
    raw.materials.push_back(Material{mid, "MAT_SIMPLIFIED_RUBBER/FOAM", deck.loc(c1), {}});
}

void resolve_curve_materials(RawDeck& raw, const std::vector<Curve>& curves, const std::map<id_t, index_t>& curve_index) {
    for (const CurveMaterial& cm : raw.curve_materials) {
        Material& mat = raw.materials.at(cm.slot);
        const std::string kw = cm.keyword.substr(1);
        const auto it = curve_index.find(cm.curve);
        if (it == curve_index.end())
            throw InputError(cm.loc, kw, cm.field,
                             fmt::format("material {} refers to curve {}, which does not exist", mat.id, cm.curve));
        const Curve& c = curves.at(static_cast<std::size_t>(it->second));
        if (const auto* sr = std::get_if<material::SimplifiedRubberParameters>(&cm.params)) {
            try {
                mat.law = material::SimplifiedRubber::from(*sr, c.x, c.y);
            } catch (const std::invalid_argument& e) {
                std::string_view why = e.what();  // "LC/TBID: ...": the error names the field already
                if (why.starts_with("LC/TBID: ")) why.remove_prefix(9);
                throw InputError(cm.loc, kw, cm.field, fmt::format("material {}, curve {}: {}", mat.id, cm.curve, why));
            }
            continue;
        }
        material::OgdenParameters p = std::get<material::OgdenParameters>(cm.params);
        std::vector<real_t> stretch, nominal;
        material::curve_to_nominal(c.x, c.y, p.sgl, p.sw, p.st, stretch, nominal);
        material::OgdenFit fit;
        try {
            fit = material::fit_ogden(stretch, nominal, p.n, static_cast<material::OgdenTest>(p.data));
        } catch (const std::invalid_argument& e) {
            throw InputError(cm.loc, kw, cm.field, fmt::format("material {}, curve {}: {}", mat.id, cm.curve, e.what()));
        }
        for (int i = 0; i < p.n; ++i) {
            p.mu[i] = fit.mu[static_cast<std::size_t>(i)];
            p.alpha[i] = fit.alpha[static_cast<std::size_t>(i)];
        }
        real_t two_g = 0;
        for (int i = 0; i < p.n; ++i) two_g += p.mu[i] * p.alpha[i];
        if (!(two_g > 0))
            throw InputError(cm.loc, kw, cm.field,
                             fmt::format("material {}: the {}-term fit to curve {} has a small-strain shear modulus "
                                         "1/2 sum MUi*ALPHAi = {:.4g}, not > 0 (RMS residual {:.3g} of RMS data {:.3g})",
                                         mat.id, p.n, cm.curve, 0.5 * two_g, fit.rms_error, fit.rms_data));
        if (const auto err = p.validate())
            throw InputError(cm.loc, kw, cm.field,
                             fmt::format("material {}: the {}-term fit to curve {} is unusable ({}: {}); RMS residual "
                                         "{:.3g} of RMS data {:.3g}",
                                         mat.id, p.n, cm.curve, err->field, err->message, fit.rms_error, fit.rms_data));
        std::string pairs;
        for (int i = 0; i < p.n; ++i) pairs += fmt::format("{}(mu{} = {:.6g}, alpha{} = {:.6g})", i ? ", " : "", i + 1, p.mu[i], i + 1, p.alpha[i]);
        raw.warnings.push_back(fmt::format("{}:{}: {}: material {}: {} fitted to curve {}: {}; RMS residual {:.3g} of RMS "
                                           "nominal stress {:.3g}",
                                           cm.loc.file, cm.loc.line, cm.keyword, mat.id,
                                           p.n == 1 ? "one Ogden pair" : fmt::format("{} Ogden pairs", p.n), cm.curve,
                                           pairs, fit.rms_error, fit.rms_data));
        mat.law = material::Ogden::from(p);
    }
    raw.curve_materials.clear();
}

void resolve_material_curves(std::vector<Material>& materials, const std::map<id_t, index_t>& curve_index) {
    for (auto& mat : materials) {
        auto* mm = std::get_if<MuscleMaterial>(&mat.law);
        if (mm == nullptr) continue;
        auto resolve = [&](index_t& slot, const char* field) {
            if (slot == k_no_index) return;
            const auto it = curve_index.find(slot);
            if (it == curve_index.end())
                throw InputError(mat.loc, "MAT_MUSCLE", field,
                                 fmt::format("material {} refers to curve {}, which does not exist", mat.id, slot));
            slot = it->second;
        };
        resolve(mm->alm_curve, "ALM");
        resolve(mm->sfr_curve, "SFR");
        resolve(mm->svs_curve, "SVS");
        resolve(mm->svr_curve, "SVR");
        resolve(mm->ssp_curve, "SSP");
    }
}

}  // namespace myodyn::io::detail
