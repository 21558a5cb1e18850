#pragma once
// An object made by a plugin, holding the plugin's library loaded for as long as it lives.
#include <memory>

namespace strand {

template <class T>
class PluginPtr {
 public:
  PluginPtr() = default;
  PluginPtr(std::unique_ptr<T> object, std::shared_ptr<const void> library)
      : library_(std::move(library)), object_(std::move(object)) {}
  T* get() const { return object_.get(); }
  T* operator->() const { return object_.get(); }
  T& operator*() const { return *object_; }
  explicit operator bool() const { return static_cast<bool>(object_); }

 private:
  std::shared_ptr<const void> library_;  // declared first so that it is released last
  std::unique_ptr<T> object_;
};

}  // namespace strand
