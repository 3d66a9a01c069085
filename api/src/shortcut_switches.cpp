#include "modjscc/api/shortcut_switches.hpp"

#include <functional>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::api {
namespace {

using simulate::SchemeTraits;
using simulate::Shortcuts;

struct Definition {
  ShortcutSwitch info;
  std::function<bool(const SchemeTraits&)> reads;
  std::function<void(Shortcuts&, const std::string&)> set;
  std::function<std::string(const Shortcuts&)> value;  // the current value's text
};

template <class E>
Definition choice_switch(const std::string& name, E Shortcuts::*member, std::string help,
                         std::function<bool(const SchemeTraits&)> reads) {
  return {{name, choice_names<E>(), choice_name(Shortcuts{}.*member), std::move(help)},
          std::move(reads),
          [name, member](Shortcuts& s, const std::string& text) {
            s.*member = parse_choice<E>(name, text);
          },
          [member](const Shortcuts& s) { return choice_name(s.*member); }};
}

Definition factor_switch(const std::string& name, double Shortcuts::*member, std::string help,
                         std::function<bool(const SchemeTraits&)> reads) {
  return {{name, {}, "1", std::move(help)},
          std::move(reads),
          [name, member](Shortcuts& s, const std::string& text) {
            const double factor = parse_number(name, text);
            if (!(factor > 0 && factor <= 100)) throw invalid_parameter(name, factor, "(0, 100]");
            s.*member = factor;
          },
          [member](const Shortcuts& s) { return format_number(s.*member); }};
}

bool sends_state(const SchemeTraits& t) {
  return t.uses_scaling;
}

const std::vector<Definition>& definitions() {
  static const std::vector<Definition> all{
      choice_switch("first_state", &Shortcuts::first_state,
                    "X_1: plant-noise (W_0, the paper's X_0 = 0) or zero (Fig. 4's code started "
                    "at X_1 = 0, so its running cost averages in a nearly free first step)",
                    [](const SchemeTraits&) { return true; }),
      choice_switch("si_noise", &Shortcuts::si_noise,
                    "Schemes 4-5: the SI noise of model (b), s2 times prediction (P_{t|t-1}, as "
                    "stated) or state-power (the sensor's P_X, as Figs. 4-5's code scaled it)",
                    sends_state),
      factor_switch("linear_mse_factor", &Shortcuts::linear_mse_factor,
                    "Schemes 4-5, linear code: its P_{t|t} times this in the filter and the "
                    "power recursion (Fig. 4's code: 0.72, i.e. 10^(-2.85/20), a tuned "
                    "correction); in (0, 100]",
                    [](const SchemeTraits& t) {
                      return sends_state(t) && t.code == simulate::SensorCode::linear;
                    }),
      choice_switch("modulo_mse", &Shortcuts::modulo_mse,
                    "Schemes 4-5, modulo code: the P_{t|t} of the power recursion and the next "
                    "prediction: posterior (the decoder's exact variance), constant (Fig. 4's "
                    "code: 10^(-1/20) (1-rho_c^2)/(1+(1-rho_c^2) SNR) sigma_W^2, 0.0964 at SNR 6 "
                    "dB, rho_c = 0.9) or linear-minus-1db (Fig. 5's code: P_{t|t-1} / (1 + SNR "
                    "P'/P'_X) times 10^(-1/20), i.e. lowered by 0.5 dB, P' and P'_X "
                    "those of a linear code without SI at power factor 0.925 run alongside)",
                    [](const SchemeTraits& t) { return sends_state(t) && t.uses_modulo_code; }),
      factor_switch("power_factor", &Shortcuts::power_factor,
                    "Schemes 4-5: the sensor scales by this times its P_X (Fig. 5's code: 0.925 "
                    "linear, 1.65 modulo, tuned by hand toward E[A^2] = 1); in (0, 100]",
                    sends_state),
      choice_switch("reference_at_sensor", &Shortcuts::reference_at_sensor,
                    "Scheme 5: the R' of the sensor's power model: range (like its gain, as "
                    "stated) or known (the true R_t, as Fig. 5's code had it)",
                    [](const SchemeTraits& t) { return t.uses_reference_range; }),
      choice_switch("decoder_si", &Shortcuts::decoder_si,
                    "the controller's SI: real (Y_t), none (linear and two-sided codes: Fig. 5's "
                    "code decoded them without SI) or synthetic (Schemes 4-5, modulo: Fig. 5's "
                    "code drew rho_s X_t/sqrt(P_X) + sqrt(1-rho_s^2) N(0,1), rho_s^2 = 1 - "
                    "P_{t|t-1}/P_X)",
                    [](const SchemeTraits&) { return true; }),
      choice_switch("tracking_cost", &Shortcuts::tracking_cost,
                    "Scheme 5: the cost reported, augmented-state (q X_t^2 + q eta_t^2, the state "
                    "part z^T Q z, Q = q I, that the paper says Fig. 5 plots), tracking-error "
                    "(q (X_t - R_t)^2, an option) or state-and-control (q X_t^2 + r U_t^2, what "
                    "Fig. 5's code plotted)",
                    [](const SchemeTraits& t) { return t.uses_reference; }),
      choice_switch("eta_start", &Shortcuts::eta_start,
                    "Scheme 5: the integral state and its estimate at t = 1, reference (R: the "
                    "paper's eta_0 = etahat_0 = R_0, as Fig. 5's code started it too) or zero",
                    [](const SchemeTraits& t) { return t.uses_reference; }),
      choice_switch("draw", &Shortcuts::draw,
                    "randomized scaling: per-run (each run its own L'_t draws) or shared (one "
                    "draw per step for all runs, as the authors' code drew them)",
                    sends_state),
  };
  return all;
}

}  // namespace

const std::vector<ShortcutSwitch>& shortcut_switches() {
  static const std::vector<ShortcutSwitch> infos = [] {
    std::vector<ShortcutSwitch> out;
    for (const Definition& d : definitions()) out.push_back(d.info);
    return out;
  }();
  return infos;
}

void apply_shortcuts(const ShortcutValues& values, const SchemeTraits& traits,
                     const std::string& scheme_words, Shortcuts& shortcuts) {
  for (const auto& [name, text] : values) {
    const Definition* found = nullptr;
    for (const Definition& d : definitions())
      if (d.info.name == name) found = &d;
    if (!found) {
      std::vector<std::string> names;
      for (const Definition& d : definitions()) names.push_back(d.info.name);
      throw invalid_parameter::not_one_of("shortcut", name, names);
    }
    found->set(shortcuts, text);  // the value first: a bad one is named as such
    if (!found->reads(traits))
      throw conflicting_parameters(parameter_name(name) + " is not read by " + scheme_words);
  }
}

std::string describe_shortcuts(const Shortcuts& shortcuts) {
  std::string text;
  for (const Definition& d : definitions()) {
    const std::string value = d.value(shortcuts);
    if (value != d.info.stated) text += (text.empty() ? "" : ", ") + d.info.name + " " + value;
  }
  return text;
}

}  // namespace modjscc::api
