#pragma once
// A name -> factory map per interface, filled by static registrars in each model's own file
// (LAMMPS styles): adding a geometry source or an integrator touches no other file.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fracsim {

/// The registered implementations of Interface, by their input name.
template <class Interface> class Registry {
public:
  using Factory = std::function<std::unique_ptr<Interface>()>;

  /// The one registry of this interface.
  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  /// Registers `factory` under `name` (the value users write in the deck).
  void add(const std::string& name, Factory factory) { factories_[name] = std::move(factory); }

  /// Whether `name` is registered.
  bool has(const std::string& name) const { return factories_.count(name) > 0; }

  /// A new instance of the implementation registered as `name`; nullptr when there is none.
  std::unique_ptr<Interface> create(const std::string& name) const {
    auto it = factories_.find(name);
    return it == factories_.end() ? nullptr : it->second();
  }

  /// Registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& entry : factories_)
      result.push_back(entry.first);
    return result;
  }

private:
  std::map<std::string, Factory> factories_;
};

/// Registers Implementation as `name` in Registry<Interface> when its file is loaded.
template <class Interface, class Implementation> struct Registrar {
  explicit Registrar(const std::string& name) {
    Registry<Interface>::instance().add(name, [] { return std::make_unique<Implementation>(); });
  }
};

} // namespace fracsim
