# standalone: libktcriser (the 1D riser solver as a library: static + shared +
# pkg-config, header ktc/riser1d.h) and riser1d, its command-line client, linked
# against closures-c (pkg-config ktc) and GSL.
TOP    := $(abspath ..)
BUILD  ?= $(TOP)/build
BUILD  := $(abspath $(BUILD))
SAN    ?= 0
CC     ?= cc
CFLAGS := -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wshadow -O2 -g -ffp-contract=off -fPIC
ifeq ($(SAN),1)
CFLAGS += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
PKG    := PKG_CONFIG_PATH=$(BUILD)/lib/pkgconfig pkg-config
# the source tree's riser1d.h first: the installed copy may be older (it is copied after the objects)
KTC_CFLAGS := -Iinclude $(shell $(PKG) --cflags ktc)
GSL_LIBS := $(shell pkg-config --libs gsl)
LIBS   := $(BUILD)/lib/libktc.a $(GSL_LIBS) -lm -pthread
HDRS   := $(wildcard src/*.h) include/ktc/riser1d.h
LIB_SRCS := $(filter-out src/main.c,$(wildcard src/*.c))
LIB_OBJS := $(patsubst src/%.c,$(BUILD)/obj/standalone/%.o,$(LIB_SRCS))
MAIN_OBJ := $(BUILD)/obj/standalone/main.o
BIN    := $(BUILD)/bin/riser1d
LIBA   := $(BUILD)/lib/libktcriser.a
LIBSO  := $(BUILD)/lib/libktcriser.so
PC     := $(BUILD)/lib/pkgconfig/ktcriser.pc
HDR_OUT := $(BUILD)/include/ktc/riser1d.h

all: $(LIBA) $(LIBSO) $(PC) $(HDR_OUT) $(BIN) tests

# library objects: only the public API is exported from the shared library
$(BUILD)/obj/standalone/%.o: src/%.c $(HDRS) $(BUILD)/lib/libktc.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -fvisibility=hidden $(KTC_CFLAGS) -c $< -o $@

$(LIBA): $(LIB_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $(LIB_OBJS)

# the shared library finds libktc.so next to itself
$(LIBSO): $(LIB_OBJS) $(BUILD)/lib/libktc.so
	@mkdir -p $(dir $@)
	$(CC) -shared -Wl,-soname,libktcriser.so -Wl,-rpath,'$$ORIGIN' $(if $(filter 1,$(SAN)),-fsanitize=address$(,)undefined) \
	  -o $@ $(LIB_OBJS) -L$(BUILD)/lib -lktc $(GSL_LIBS) -lm -pthread

# copy-if-different: an unchanged header keeps its installed timestamp
$(HDR_OUT): include/ktc/riser1d.h
	@mkdir -p $(dir $@)
	@cmp -s $< $@ || { cp -f $< $@.tmp && mv -f $@.tmp $@ && echo "installed $@"; }

$(PC): Makefile
	@mkdir -p $(dir $@)
	@printf '%s\n' \
	  'prefix=$(BUILD)' \
	  'libdir=$${prefix}/lib' \
	  'includedir=$${prefix}/include' \
	  '' \
	  'Name: ktcriser' \
	  'Description: the 1D riser solver of ktc (fully developed gas-solid flow) as a library' \
	  'Version: 0.1.0' \
	  'Requires: ktc' \
	  'Requires.private: gsl' \
	  'Cflags: -I$${includedir}' \
	  'Libs: -L$${libdir} -lktcriser' \
	  'Libs.private: -lm -pthread' > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || { mv -f $@.tmp $@ && echo "wrote $@"; }

# riser1d: a client of the static library, itself linked statically (GSL
# and the C library too; not with the sanitizers, which need the shared C
# library): a design study runs it thousands of times, and the dynamic
# loader's relocations cost 3-4 ms of an 18 ms run (measured: 40 runs of
# riser1d on tutorials/standalone/paper_Vs10_Gs300 each, alternated, 18.3 ms
# linked dynamically against 14.8 ms statically). STATIC=0 links it dynamically.
STATIC ?= 1
BIN_LDFLAGS := $(if $(and $(filter 1,$(STATIC)),$(filter-out 1,$(SAN))),-static)
$(BIN): $(MAIN_OBJ) $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(BIN_LDFLAGS) -o $@ $(MAIN_OBJ) $(LIBA) $(LIBS)

clean:
	rm -rf $(BUILD)/obj/standalone $(BIN) $(LIBA) $(LIBSO) $(PC) $(HDR_OUT)

.PHONY: all clean

# test program of tests/standalone (links the solver objects)
TEST_JAC := $(BUILD)/tests/standalone_test_jacobian
# riser1d linked dynamically, for valgrind (memcheck cannot follow malloc in
# a static executable)
BIN_DYN := $(BUILD)/tests/riser1d_dynamic
TEST_NUMFMT := $(BUILD)/tests/standalone_test_numfmt
TEST_DEF := $(BUILD)/tests/standalone_test_defaults
TEST_ALLOC := $(BUILD)/tests/standalone_test_alloc
TEST_NEWTON := $(BUILD)/tests/standalone_test_newton
tests: $(TEST_JAC) $(TEST_NUMFMT) $(TEST_DEF) $(TEST_ALLOC) $(TEST_NEWTON) $(BIN_DYN)
$(BIN_DYN): $(MAIN_OBJ) $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -o $@ $(MAIN_OBJ) $(LIBA) $(LIBS)
$(TEST_JAC): $(TOP)/tests/standalone/test_jacobian.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(KTC_CFLAGS) -Isrc $< -o $@ $(LIBA) $(LIBS)
$(TEST_NUMFMT): $(TOP)/tests/standalone/test_numfmt.c src/numfmt.c src/numfmt.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Isrc $< src/numfmt.c -o $@ -lm
$(TEST_DEF): $(TOP)/tests/standalone/test_defaults.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(KTC_CFLAGS) -I include $< -o $@ $(LIBA) $(LIBS)
$(TEST_NEWTON): $(TOP)/tests/standalone/test_newton.c src/newton.c src/newton.h src/clock.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Isrc $< src/newton.c -o $@ -lm
$(TEST_ALLOC): $(TOP)/tests/standalone/test_alloc.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(KTC_CFLAGS) -I include $< -o $@ $(LIBA) $(LIBS)
.PHONY: tests
, := ,
