#pragma once
// What a plugin library exports: an ABI record, checked by the loader before anything else,
// and one registration entry point. A plugin source file ends with
//
//   STRAND_PLUGIN("my_plugin", "1.0.0", register_my_plugin)
//
// where `void register_my_plugin(strand::Registrar&)` adds its types.
#include <Eigen/Core>
#include <boost/config.hpp>
#include <boost/dll/alias.hpp>

#include "core/plugin/registry.hpp"

/// Bumped whenever an interface a plugin implements or calls changes (and only then: the
/// System's layout is not part of it). The history is in docs/plugin-abi.md.
#define STRAND_ABI_VERSION 10u

#define STRAND_DETAIL_STR2(x) #x
#define STRAND_DETAIL_STR(x) STRAND_DETAIL_STR2(x)
/// What else must agree between host and plugin: the C++ library ABI and the Eigen version
/// (Eigen types cross the boundary).
#define STRAND_BUILD_SIGNATURE                                                        \
  "cxx11abi=" STRAND_DETAIL_STR(_GLIBCXX_USE_CXX11_ABI) ";eigen=" STRAND_DETAIL_STR( \
      EIGEN_WORLD_VERSION) "." STRAND_DETAIL_STR(EIGEN_MAJOR_VERSION) "." STRAND_DETAIL_STR(EIGEN_MINOR_VERSION)

namespace strand {

/// The record every plugin exports as `strand_plugin_abi` (plain C layout).
extern "C" struct PluginAbi {
  unsigned abi_version;
  const char* build_signature;
  const char* plugin_name;
  const char* plugin_version;
};

using PluginRegisterFn = void(Registrar&);

}  // namespace strand

#define STRAND_PLUGIN(NAME, VERSION, REGISTER_FN)                                        \
  extern "C" BOOST_SYMBOL_EXPORT const ::strand::PluginAbi strand_plugin_abi{            \
      STRAND_ABI_VERSION, STRAND_BUILD_SIGNATURE, NAME, VERSION};                        \
  BOOST_DLL_ALIAS(REGISTER_FN, strand_plugin_register)
