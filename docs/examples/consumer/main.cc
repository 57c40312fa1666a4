// Prints the closed-form J and ∇J of the paper's cart-pole for the centre of its initial
// policies, using an installed natgrad.
#include <iostream>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"

int main() {
  const natgrad::reference::DiscountedLqReference reference(natgrad::CartPole(),
                                                            natgrad::CartPoleCentrePolicy());
  std::cout << "J = " << reference.J() << "\ngrad J = " << reference.Gradient().transpose() << "\n";
}
