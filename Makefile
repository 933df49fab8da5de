# softgl: build, test and install the C library.
#
#   make                 release build of libsoftgl.so / libsoftgl.a, plus
#                        target/release/osmesa/libOSMesa.so.8 (the same
#                        library under Mesa's name, for LD_LIBRARY_PATH use)
#   make test            every test of the workspace, release mode
#   make install PREFIX=/usr/local DESTDIR=
#   make uninstall PREFIX=/usr/local DESTDIR=
#   make regen           regenerate gl.h, gl.rs, missing.rs, the README table

CARGO ?= cargo
PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
VERSION := 0.1.0
SOMAJOR := 0
INSTALL ?= install

# cargo's output folder, honouring CARGO_TARGET_DIR like cargo itself.
TARGET_DIR := $(if $(CARGO_TARGET_DIR),$(CARGO_TARGET_DIR),target)
REL := $(TARGET_DIR)/release

# What a static link of libsoftgl.a needs besides it (the Rust standard
# library's system dependencies on Linux, from `rustc --print
# native-static-libs`); goes into softgl.pc's Libs.private.
LIBS_PRIVATE := -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc

HEADERS := include/GL/gl.h include/GL/osmesa.h

.PHONY: all build test install uninstall regen

all: build
	mkdir -p $(REL)/osmesa
# A copy, not a symlink, written under a temporary name first so that a
# running program never maps a half-written library (same as the harness).
	cp $(REL)/libsoftgl.so $(REL)/osmesa/libOSMesa.so.8.tmp
	mv -f $(REL)/osmesa/libOSMesa.so.8.tmp $(REL)/osmesa/libOSMesa.so.8
	ln -sfn libOSMesa.so.8 $(REL)/osmesa/libOSMesa.so

build:
	$(CARGO) build --release -p softgl-capi

test:
	$(CARGO) test --workspace --release

regen:
	$(CARGO) run -p glgen

# Installs only what `make` built; run `make` first (as a normal user) so
# that `sudo make install` never runs cargo as root.
install:
	@test -f $(REL)/libsoftgl.so || { echo "run 'make' first"; exit 1; }
	$(INSTALL) -d $(DESTDIR)$(INCLUDEDIR)/GL $(DESTDIR)$(LIBDIR)/osmesa $(DESTDIR)$(LIBDIR)/pkgconfig
	$(INSTALL) -m 644 $(HEADERS) $(DESTDIR)$(INCLUDEDIR)/GL/
	$(INSTALL) -m 755 $(REL)/libsoftgl.so $(DESTDIR)$(LIBDIR)/libsoftgl.so.$(VERSION)
	ln -sfn libsoftgl.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libsoftgl.so.$(SOMAJOR)
	ln -sfn libsoftgl.so.$(SOMAJOR) $(DESTDIR)$(LIBDIR)/libsoftgl.so
	$(INSTALL) -m 644 $(REL)/libsoftgl.a $(DESTDIR)$(LIBDIR)/libsoftgl.a
# Mesa's name, for programs linked with -lOSMesa: point LD_LIBRARY_PATH
# at $(LIBDIR)/osmesa to run them on softgl.
	$(INSTALL) -m 755 $(REL)/libsoftgl.so $(DESTDIR)$(LIBDIR)/osmesa/libOSMesa.so.8
	ln -sfn libOSMesa.so.8 $(DESTDIR)$(LIBDIR)/osmesa/libOSMesa.so
	sed -e 's|@PREFIX@|$(PREFIX)|g' \
	    -e 's|@LIBDIR@|$(LIBDIR)|g' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' \
	    -e 's|@VERSION@|$(VERSION)|g' \
	    -e 's|@LIBS_PRIVATE@|$(LIBS_PRIVATE)|g' \
	    softgl.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/softgl.pc
	chmod 644 $(DESTDIR)$(LIBDIR)/pkgconfig/softgl.pc

uninstall:
	rm -f $(addprefix $(DESTDIR)$(INCLUDEDIR)/GL/,$(notdir $(HEADERS)))
	rm -f $(DESTDIR)$(LIBDIR)/libsoftgl.so.$(VERSION) \
	      $(DESTDIR)$(LIBDIR)/libsoftgl.so.$(SOMAJOR) \
	      $(DESTDIR)$(LIBDIR)/libsoftgl.so \
	      $(DESTDIR)$(LIBDIR)/libsoftgl.a \
	      $(DESTDIR)$(LIBDIR)/osmesa/libOSMesa.so.8 \
	      $(DESTDIR)$(LIBDIR)/osmesa/libOSMesa.so \
	      $(DESTDIR)$(LIBDIR)/pkgconfig/softgl.pc
	rmdir $(DESTDIR)$(LIBDIR)/osmesa 2>/dev/null || true
