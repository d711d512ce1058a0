#include "models/arx.h"

namespace mixsim {

ArxCoefficients ArxCoefficients::Paper() {
  ArxCoefficients a;
  a.c = {-3.0227, 3.3543, -1.6329, 0.3014};
  a.b = {0.0063, -0.0303, 0.0495, -0.0254};
  return a;
}

double ArxCoefficients::DcGain() const {
  double sb = 0.0, sc = 1.0;
  for (int i = 0; i < 4; ++i) {
    sb += b[i];
    sc += c[i];
  }
  return sb / sc;
}

double ArxPredict(const ArxCoefficients& arx, const History4& y_hist, const History4& u_hist) {
  double v = 0.0;
  for (int i = 0; i < 4; ++i) v += -arx.c[i] * y_hist[i] + arx.b[i] * u_hist[i];
  return v;
}

}  // namespace mixsim
