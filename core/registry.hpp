#pragma once
// The component types a netlist may name. Registration is explicit (one
// Register...(Registry&) per domain) so static linking never drops a type.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/component.hpp"

namespace hydromech::core {

class Registry {
 public:
  using Factory = std::function<std::unique_ptr<ComponentBase>(const Parameters&)>;
  struct Entry {
    const Declaration* declaration;
    Factory create;
  };

  template <typename C>
  void Add() {
    Insert(C::kDeclaration, [](const Parameters& p) { return std::make_unique<C>(p); });
  }
  void Insert(const Declaration& decl, Factory create);
  const Entry* Find(const std::string& type) const;
  const std::map<std::string, Entry>& entries() const { return entries_; }

 private:
  std::map<std::string, Entry> entries_;
};

}  // namespace hydromech::core
