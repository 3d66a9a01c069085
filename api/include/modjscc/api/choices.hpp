#pragma once
/// \file
/// The words a user types for the library's enums (`--scheme modulo`, `scheme="two-sided"`):
/// one table per enum, so that both faces accept and print the same words.

#include <array>
#include <string>
#include <vector>

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/optimize/horizon.hpp"
#include "modjscc/simulate/closed_loop.hpp"

namespace modjscc::api {

/// The output format of `table`: CSV with a provenance line, or one JSON object per line.
enum class TableFormat { csv, jsonl };

/// The format of a figure: a PNG bitmap, or SVG or PDF vector graphics (gnuplot's pngcairo, svg
/// and pdfcairo terminals).
enum class FigureFormat { png, svg, pdf };

/// The encoder family `optimize` searches: the modulo family (alpha, beta, Delta), or the sloped
/// one (its central cells each with their own slope and offset, optimize/sloped_family.hpp).
enum class EncoderFamily { modulo, sloped };

/// What a `table` row holds: the modulo optimum of one representative, or the ceiling
/// (best_scalar_mapping) against both representatives' optima.
enum class TableRows { optimum, ceiling };

/// Which curves of `reproduce fig4|fig5` to draw (Fig. 3 has one set).
enum class FigureMode {
  published,  ///< the authors' code (docs/paper-differences.md): their gain range, draws,
              ///< shortcuts, T and runs
  stated,     ///< the schemes as the paper states them, at the caption's and the authors' range
  both,
};

/// One word of an enum.
template <class E>
struct Choice {
  E value;
  const char* name;
};

/// The words of enum E, in the order help texts list them (specialized below).
template <class E>
struct Choices;

template <>
struct Choices<EncoderFamily> {
  static constexpr std::array<Choice<EncoderFamily>, 2> list{
      {{EncoderFamily::modulo, "modulo"}, {EncoderFamily::sloped, "sloped"}}};
};

template <>
struct Choices<TableRows> {
  static constexpr std::array<Choice<TableRows>, 2> list{
      {{TableRows::optimum, "optimum"}, {TableRows::ceiling, "ceiling"}}};
};

template <>
struct Choices<Representative> {
  static constexpr std::array<Choice<Representative>, 2> list{
      {{Representative::lattice, "lattice"}, {Representative::centroid, "centroid"}}};
};
template <>
struct Choices<simulate::Scheme> {
  static constexpr std::array<Choice<simulate::Scheme>, 5> list{
      {{simulate::Scheme::two_sided, "two-sided"},
       {simulate::Scheme::linear, "linear"},
       {simulate::Scheme::modulo, "modulo"},
       {simulate::Scheme::uncertain, "uncertain"},
       {simulate::Scheme::tracking, "tracking"}}};
};
template <>
struct Choices<simulate::SensorCode> {
  static constexpr std::array<Choice<simulate::SensorCode>, 3> list{
      {{simulate::SensorCode::modulo, "modulo"},
       {simulate::SensorCode::linear, "linear"},
       {simulate::SensorCode::two_sided, "two-sided"}}};
};
template <>
struct Choices<simulate::Scaling> {
  static constexpr std::array<Choice<simulate::Scaling>, 2> list{
      {{simulate::Scaling::worst_case, "worst"}, {simulate::Scaling::randomized, "random"}}};
};
template <>
struct Choices<simulate::MseUpdate> {
  static constexpr std::array<Choice<simulate::MseUpdate>, 2> list{
      {{simulate::MseUpdate::sdr, "sdr"}, {simulate::MseUpdate::linear_minus_1db, "authors"}}};
};
template <>
struct Choices<simulate::DecoderPrior> {
  static constexpr std::array<Choice<simulate::DecoderPrior>, 2> list{
      {{simulate::DecoderPrior::prediction, "prediction"},
       {simulate::DecoderPrior::state_power, "authors"}}};
};
template <>
struct Choices<simulate::PxRecursion> {
  static constexpr std::array<Choice<simulate::PxRecursion>, 3> list{
      {{simulate::PxRecursion::compound, "compound"},
       {simulate::PxRecursion::current_step, "current-step"},
       {simulate::PxRecursion::oracle, "oracle"}}};
};
template <>
struct Choices<simulate::FirstState> {
  static constexpr std::array<Choice<simulate::FirstState>, 2> list{
      {{simulate::FirstState::plant_noise, "plant-noise"}, {simulate::FirstState::zero, "zero"}}};
};
template <>
struct Choices<simulate::SiNoise> {
  static constexpr std::array<Choice<simulate::SiNoise>, 2> list{
      {{simulate::SiNoise::prediction, "prediction"},
       {simulate::SiNoise::state_power, "state-power"}}};
};
template <>
struct Choices<simulate::ModuloMse> {
  static constexpr std::array<Choice<simulate::ModuloMse>, 3> list{
      {{simulate::ModuloMse::posterior, "posterior"},
       {simulate::ModuloMse::constant, "constant"},
       {simulate::ModuloMse::linear_minus_1db, "linear-minus-1db"}}};
};
template <>
struct Choices<simulate::DecoderSi> {
  static constexpr std::array<Choice<simulate::DecoderSi>, 3> list{
      {{simulate::DecoderSi::real, "real"},
       {simulate::DecoderSi::none, "none"},
       {simulate::DecoderSi::synthetic, "synthetic"}}};
};
template <>
struct Choices<simulate::ReferenceAtSensor> {
  static constexpr std::array<Choice<simulate::ReferenceAtSensor>, 2> list{
      {{simulate::ReferenceAtSensor::range, "range"},
       {simulate::ReferenceAtSensor::known, "known"}}};
};
template <>
struct Choices<simulate::TrackingCost> {
  static constexpr std::array<Choice<simulate::TrackingCost>, 3> list{
      {{simulate::TrackingCost::augmented_state, "augmented-state"},
       {simulate::TrackingCost::tracking_error, "tracking-error"},
       {simulate::TrackingCost::state_and_control, "state-and-control"}}};
};
template <>
struct Choices<simulate::EtaStart> {
  static constexpr std::array<Choice<simulate::EtaStart>, 2> list{
      {{simulate::EtaStart::reference, "reference"}, {simulate::EtaStart::zero, "zero"}}};
};
template <>
struct Choices<simulate::Draw> {
  static constexpr std::array<Choice<simulate::Draw>, 2> list{
      {{simulate::Draw::per_run, "per-run"}, {simulate::Draw::shared, "shared"}}};
};
template <>
struct Choices<FigureMode> {
  static constexpr std::array<Choice<FigureMode>, 3> list{{{FigureMode::published, "published"},
                                                           {FigureMode::stated, "stated"},
                                                           {FigureMode::both, "both"}}};
};
template <>
struct Choices<optimize::CoefficientSchedule> {
  static constexpr std::array<Choice<optimize::CoefficientSchedule>, 2> list{
      {{optimize::CoefficientSchedule::fixed, "fixed"},
       {optimize::CoefficientSchedule::adaptive, "adaptive"}}};
};
template <>
struct Choices<FigureFormat> {
  static constexpr std::array<Choice<FigureFormat>, 3> list{
      {{FigureFormat::png, "png"}, {FigureFormat::svg, "svg"}, {FigureFormat::pdf, "pdf"}}};
};
template <>
struct Choices<TableFormat> {
  static constexpr std::array<Choice<TableFormat>, 2> list{
      {{TableFormat::csv, "csv"}, {TableFormat::jsonl, "jsonl"}}};
};

/// The words of enum E.
template <class E>
std::vector<std::string> choice_names() {
  std::vector<std::string> names;
  for (const Choice<E>& choice : Choices<E>::list) names.emplace_back(choice.name);
  return names;
}

/// The word for `value`.
template <class E>
std::string choice_name(E value) {
  for (const Choice<E>& choice : Choices<E>::list)
    if (choice.value == value) return choice.name;
  return "";
}

/// The value `text` names; underscores read as dashes (Python's "two_sided" is "two-sided").
/// Throws invalid_parameter naming `field` for any other word.
template <class E>
E parse_choice(const std::string& field, const std::string& text) {
  std::string word = text;
  for (char& c : word)
    if (c == '_') c = '-';
  for (const Choice<E>& choice : Choices<E>::list)
    if (word == choice.name) return choice.value;
  throw invalid_parameter::not_one_of(field, text, choice_names<E>());
}

}  // namespace modjscc::api
