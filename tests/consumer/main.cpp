// Uses a little of every module through the umbrella header, and checks the results.
#include <cmath>
#include <cstdio>
#include <modjscc/modjscc.hpp>

int main() {
  using namespace modjscc;
  const ModuloEncoder f(0, 1.6, 2.2);
  const double sdr = quadrature::sdr_modulo(f, Setting::from_snr_db(1, 0.111111, 10)).sdr;
  const simulate::ModuloController controller(f, from_db(10));
  const double xhat = controller.decode(0.4, 0.7, 0.0, 1.0, 0.111111, 1.0);
  const ModuloEncoder g =
      optimize::CoefficientTable::shipped(Representative::lattice).at(10.0, 9.5);
  const ControlSetup plant(2, 1, from_db(6), 5, 1);
  const double bound = two_sided_steady_state(plant, SiModel::correlation(0.9)).cost;
  api::SdrRequest request;  // the request layer gives the same SDR
  request.setting.snr_db = 10;
  request.setting.pz = 0.111111;
  request.alpha = 0;
  request.beta = 1.6;
  request.delta = 2.2;
  const double same = api::to_json(api::run_sdr(request)).at("sdr").get<double>();
  const bool ok = std::isfinite(sdr) && sdr > 11 && same == sdr && std::isfinite(xhat) &&
                  g.delta() > 0 && std::abs(bound - 9.9666) < 1e-3;
  std::printf("modjscc consumer: sdr %.6f, decode %.6f, table delta %.4f, bound %.4f: %s\n", sdr,
              xhat, g.delta(), bound, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
