# An out-of-tree rtframe plugin, built only against the INSTALLED rtframe (its headers
# and pkg-config file), the way a user outside this repository builds one:
#
#   meson install -C build --destdir /tmp/rt        # or a plain `meson install`
#   PKG_CONFIG_PATH=/tmp/rt/usr/local/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=/tmp/rt \
#     meson setup /tmp/plugin-build tests/plugin && ninja -C /tmp/plugin-build
#   rtframe run my-set.yaml --plugin /tmp/plugin-build/rtframe-example.so
#
# (PKG_CONFIG_SYSROOT_DIR only because of the --destdir; not needed after a real
# install.) This is a project of its own: the rtframe build never enters this folder;
# tests/test_sched.c builds it in a temporary directory.
project('rtframe-example-plugin', 'c',
  default_options : ['c_std=gnu11', 'warning_level=3', 'werror=true'])
rtframe_dep = dependency('rtframe')
shared_module('rtframe-example', 'example_plugin.c',
  name_prefix : '',
  dependencies : [rtframe_dep])
