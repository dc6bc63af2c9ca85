#include "material/muscle_mat156.hpp"

#include "material/mat156_evaluator.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace myodyn::material {

id_t Mat156Params::curve_id(real_t field) {
    return field < 0 ? static_cast<id_t>(std::llround(-field)) : 0;
}

std::optional<FieldError> Mat156Params::validate() const {
    const std::pair<const char*, real_t> all[] = {{"RO", ro},   {"SNO", sno}, {"SRM", srm},
                                                  {"PIS", pis}, {"SSM", ssm}, {"CER", cer},
                                                  {"DMP", dmp}, {"ALM", alm}, {"SFR", sfr},
                                                  {"SVS", svs}, {"SVR", svr}, {"SSP", ssp}};
    for (const auto& [name, value] : all)
        if (!std::isfinite(value)) return FieldError{name, "is not a finite number"};

    if (!(ro > 0)) return FieldError{"RO", fmt::format("must be > 0 (got {})", ro)};
    if (sno < 0)
        return FieldError{"SNO", fmt::format("initial stretch ratio must be > 0, blank for 1 "
                                             "(got {})", sno)};
    if (srm < 0) return FieldError{"SRM", fmt::format("must be >= 0 (got {})", srm)};
    if (svr < 0 && !(srm > 0))
        return FieldError{"SRM", fmt::format("must be > 0 when SVR refers to a curve: it "
                                             "normalises the strain rate (got {})", srm)};
    if (pis == 0) return FieldError{"PIS", "must be nonzero: it scales every force of the law"};
    if (pis < 0 && ssp <= 0)
        return FieldError{"PIS", fmt::format(
            "PIS = {} < 0 (an active force that pushes) is accepted only without a parallel "
            "elastic element (SSP > 0): with SSP = {} the passive stress PIS*h(lambda) would push "
            "when the muscle is stretched (negative stiffness)", pis, ssp)};
    if (ssm < 0) return FieldError{"SSM", fmt::format("must be >= 0 (got {})", ssm)};
    if (ssp == 0 && !(ssm > 0))
        return FieldError{"SSM", fmt::format("must be > 0 with SSP = 0: the exponential passive "
                                             "law reaches PIS at strain SSM (got {})", ssm)};
    if (ssp == 0 && std::fabs(cer) > 700)
        return FieldError{"CER", fmt::format("|CER| must be <= 700, exp(CER) overflows "
                                             "(got {})", cer)};
    if (dmp < 0) return FieldError{"DMP", fmt::format("must be >= 0 (got {})", dmp)};
    if (alm > 1)
        return FieldError{"ALM", fmt::format("a constant activation must be in [0, 1] (got {}); "
                                             "negative values refer to a curve", alm)};
    return std::nullopt;
}

ActivationSource mat156_activation(const Mat156Params& p, const Curve* alm_curve) {
    ActivationSource src;
    if (p.alm < 0) {
        MYODYN_VERIFY(alm_curve != nullptr, "mat156_activation: ALM < 0 needs its curve");
        src.signal = TimeSignal::from_curve(alm_curve);
    } else {
        src.signal = TimeSignal::constant(p.alm);
    }
    return src;
}

CurveSample sample_curve(const Curve& c, real_t x, index_t& segment) {
    MYODYN_ASSERT(!c.x.empty() && c.x.size() == c.y.size());
    return sample_curve(CurveView(c), x, segment);
}

namespace {

std::optional<FieldError> check_curve(const char* name, real_t field, const Curve* curve) {
    if (field < 0 && curve == nullptr)
        return FieldError{name, fmt::format("refers to curve {}, which was not resolved",
                                            Mat156Params::curve_id(field))};
    if (field >= 0 && curve != nullptr)
        return FieldError{name, fmt::format("a curve is attached but the field is {} (>= 0)", field)};
    if (curve != nullptr && (curve->x.empty() || curve->x.size() != curve->y.size()))
        return FieldError{name, fmt::format("curve {} has no points", curve->id)};
    return std::nullopt;
}

}  // namespace

std::optional<FieldError> Mat156::validate() const {
    if (auto e = params.validate()) return e;
    if (auto e = check_curve("SFR", params.sfr, curves.sfr)) return e;
    if (auto e = check_curve("SVS", params.svs, curves.svs)) return e;
    if (auto e = check_curve("SVR", params.svr, curves.svr)) return e;
    if (auto e = check_curve("SSP", params.ssp, curves.ssp)) return e;
    if (curves.sfr != nullptr) {
        const real_t y_min = *std::min_element(curves.sfr->y.begin(), curves.sfr->y.end());
        if (!(y_min > 0))
            return FieldError{"SFR", fmt::format("curve {} must be > 0 everywhere: it scales the "
                                                 "maximum strain rate (minimum {})",
                                                 curves.sfr->id, y_min)};
    }
    return activation.validate();
}

real_t Mat156::stiffness_floor(real_t l_orig, real_t area) const {
    const real_t strain_scale = params.ssm > 0 ? params.ssm : 1;
    return std::fabs(params.pis) * area / (l_orig * strain_scale);
}

Mat156::State Mat156::initial_state(real_t t0) const {
    State s;
    s.activation = activation.initial_state(t0);
    return s;
}

Mat156::Response Mat156::evaluate(const Kinematics& k, const State& in, State& out) const {
    MYODYN_ASSERT(k.initial_length > 0 && k.area > 0);
    State next = in;  // `in` may alias `out`
    next.activation = activation.advance(in.activation, k.time);
    const real_t inv_l = params.initial_stretch() / k.initial_length;  // 1/l_orig
    const Response r = Mat156Evaluator(*this).respond(k.length * inv_l, k.length_rate * inv_l,
                                                      next.activation.activation, k.area, inv_l, next);
    out = next;
    return r;
}

Mat156Evaluator::Mat156Evaluator(const Mat156& law) {
    const Mat156Params& p = law.params;
    const Mat156Curves& c = law.curves;
    if (c.sfr != nullptr) sfr_ = CurveView(*c.sfr), has_sfr_ = true;
    if (c.svs != nullptr) svs_ = CurveView(*c.svs), has_svs_ = true;
    if (c.svr != nullptr) svr_ = CurveView(*c.svr), has_svr_ = true;
    sfr_on_stretch_ = p.sfr_abscissa == Mat156SfrAbscissa::stretch;
    if (c.ssp != nullptr) {
        ssp_ = CurveView(*c.ssp);
        passive_ = Passive::curve;
    } else if (p.ssp == 0) {
        passive_ = Passive::exponential;
    }
    pis_ = p.pis;
    abs_pis_ = std::fabs(p.pis);
    dmp_ = p.dmp;
    srm_ = p.srm;
    inv_srm_ = p.srm > 0 ? 1 / p.srm : 0;
    floor_coef_ = abs_pis_ / (p.ssm > 0 ? p.ssm : 1);
    cer_ = p.cer;
    if (passive_ == Passive::exponential) {
        inv_ssm_ = 1 / p.ssm;  // validated > 0 with SSP = 0
        cer_over_ssm_ = p.cer / p.ssm;
        inv_expm1_cer_ = p.cer != 0 ? 1 / std::expm1(p.cer) : 0;
    }
}

}  // namespace myodyn::material
