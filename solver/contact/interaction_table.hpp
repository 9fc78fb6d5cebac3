#pragma once
// The contact law of every pair of materials, looked up symmetrically.
#include <cstdint>
#include <optional>
#include <vector>

#include "solver/contact/contact_law.hpp"

namespace gfem {

class InteractionTable {
 public:
  explicit InteractionTable(std::size_t material_count = 0)
      : count_(material_count), laws_(material_count * material_count) {}

  void set(std::size_t a, std::size_t b, const ContactLaw& law) {
    laws_[a * count_ + b] = law;
    laws_[b * count_ + a] = law;
  }
  bool has(std::size_t a, std::size_t b) const { return laws_[a * count_ + b].has_value(); }
  const ContactLaw& get(std::size_t a, std::size_t b) const { return *laws_[a * count_ + b]; }
  std::size_t material_count() const { return count_; }

 private:
  std::size_t count_;
  std::vector<std::optional<ContactLaw>> laws_;
};

}  // namespace gfem
