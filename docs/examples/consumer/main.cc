// Prints the closed-form J and ∇J of the paper's cart-pole for the centre of its initial
// policies, using an installed natgrad.
#include <iostream>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"

int main() {
  const natgrad::GaussianLinearPolicy policy(Eigen::RowVector4d(10, 15, -90, -25),
                                             Eigen::VectorXd::Zero(1), natgrad::kPaperSigmaMin);
  const natgrad::reference::DiscountedLqReference reference(natgrad::CartPole(), policy);
  std::cout << "J = " << reference.J() << "\ngrad J = " << reference.Gradient().transpose()
            << "\n";
}
