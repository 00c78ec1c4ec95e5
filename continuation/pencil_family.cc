#include "continuation/pencil_family.h"

#include <cmath>

namespace platebif {

void PencilFamily::Derivatives(double mu, Eigen::MatrixXd* da, Eigen::MatrixXd* db) const {
  const double h = 1e-5 * (1.0 + std::abs(mu));
  Eigen::MatrixXd a_plus, b_plus, a_minus, b_minus;
  Evaluate(mu + h, &a_plus, &b_plus);
  Evaluate(mu - h, &a_minus, &b_minus);
  *da = (a_plus - a_minus) / (2.0 * h);
  *db = (b_plus - b_minus) / (2.0 * h);
}

}  // namespace platebif
