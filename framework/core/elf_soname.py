#!/usr/bin/env python3
"""elf_soname.py LIBRARY: print the DT_SONAME of the ELF shared object LIBRARY.

Used by meson.build at configure time to learn the name a library lazily loaded by
rtframe (framework/core/rtf_lazylib.h) must be dlopen'ed by, from the very file the
build would have linked. Reads ELF32/ELF64 of either byte order, so a cross build
reads the target's library. Exit status 1 (and nothing printed) when the file is not
an ELF shared object with a soname (a linker script, say): the caller then uses its
fallback.
"""
import struct
import sys


def soname(path):
    with open(path, 'rb') as f:
        data = f.read()
    if data[:4] != b'\x7fELF':
        return None
    is64 = data[4] == 2
    end = '<' if data[5] == 1 else '>'
    if is64:
        shoff, = struct.unpack_from(end + 'Q', data, 0x28)
        shentsize, shnum = struct.unpack_from(end + 'HH', data, 0x3A)
        shfmt, dynfmt = end + 'IIQQQQIIQQ', end + 'qQ'
    else:
        shoff, = struct.unpack_from(end + 'I', data, 0x20)
        shentsize, shnum = struct.unpack_from(end + 'HH', data, 0x2E)
        shfmt, dynfmt = end + 'IIIIIIIIII', end + 'iI'
    sections = [struct.unpack_from(shfmt, data, shoff + i * shentsize) for i in range(shnum)]
    for sh in sections:
        if sh[1] != 6:  # SHT_DYNAMIC
            continue
        off, size, link = sh[4], sh[5], sh[6]
        stroff = sections[link][4]
        step = struct.calcsize(dynfmt)
        for pos in range(off, off + size, step):
            tag, val = struct.unpack_from(dynfmt, data, pos)
            if tag == 0:  # DT_NULL
                break
            if tag == 14:  # DT_SONAME
                return data[stroff + val:data.index(b'\0', stroff + val)].decode()
    return None


if __name__ == '__main__':
    try:
        name = soname(sys.argv[1])
    except (OSError, struct.error, IndexError, ValueError):
        name = None
    if not name:
        sys.exit(1)
    print(name)
