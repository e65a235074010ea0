# closures-c: builds libktc (static + shared) and its pkg-config file into $(BUILD).
#   make                      -> ../build
#   make BUILD=../build-san SAN=1   -> AddressSanitizer + UBSan build
TOP    := $(abspath ..)
BUILD  ?= $(TOP)/build
BUILD  := $(abspath $(BUILD))
CC     ?= cc
OPT    ?= -O2
SAN    ?= 0
CFLAGS_BASE := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion \
               -Werror=implicit-function-declaration -fPIC -ffp-contract=off $(OPT) -g
# Array kernels: -fno-math-errno lets sqrt be one instruction (closures-c
# reads no errno; results are unchanged), and the dynamic cost model lets
# -O2 vectorise loops of unknown length. Neither changes any floating-point
# result (no reassociation, no contraction).
CFLAGS_BASE += -fno-math-errno $(shell $(CC) -fvect-cost-model=dynamic -E -x c /dev/null >/dev/null 2>&1 && echo -fvect-cost-model=dynamic)
ifeq ($(SAN),1)
CFLAGS_BASE += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
GSL_CFLAGS := $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS   := $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)

SRCS := $(wildcard src/*.c)
OBJS := $(patsubst src/%.c,$(BUILD)/obj/ktc/%.o,$(SRCS))
HDRS := $(wildcard include/ktc/*.h)
# the installed copies: one rule each, written only when the content changes,
# so a rebuild leaves their timestamps (and everything compiled against them:
# the OpenFOAM shim under wmake) alone
HDRS_OUT := $(patsubst include/ktc/%,$(BUILD)/include/ktc/%,$(HDRS))

LIBA := $(BUILD)/lib/libktc.a
LIBSO := $(BUILD)/lib/libktc.so
PC   := $(BUILD)/lib/pkgconfig/ktc.pc

all: $(LIBA) $(LIBSO) $(PC) headers $(BUILD)/bin/ktc_demo

$(BUILD)/bin/ktc_demo: examples/ktc_demo.c $(LIBA) $(HDRS_OUT)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -I$(BUILD)/include $< -o $@ $(LIBA) $(GSL_LIBS) -lm

$(BUILD)/obj/ktc/%.o: src/%.c $(HDRS) $(wildcard src/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(GSL_CFLAGS) -Iinclude -c $< -o $@

$(LIBA): $(OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $(OBJS)

$(LIBSO): $(OBJS)
	@mkdir -p $(dir $@)
	$(CC) -shared -Wl,-soname,libktc.so $(if $(filter 1,$(SAN)),-fsanitize=address$(,)undefined) -o $@ $(OBJS) $(GSL_LIBS) -lm

headers: $(HDRS_OUT)

# copy-if-different: a header touched but unchanged (a checkout, an editor)
# keeps its installed timestamp
$(BUILD)/include/ktc/%.h: include/ktc/%.h
	@mkdir -p $(dir $@)
	@cmp -s $< $@ || { cp -f $< $@.tmp && mv -f $@.tmp $@ && echo "installed $@"; }

$(PC): Makefile
	@mkdir -p $(dir $@)
	@printf '%s\n' \
	  'prefix=$(BUILD)' \
	  'libdir=$${prefix}/lib' \
	  'includedir=$${prefix}/include' \
	  '' \
	  'Name: ktc' \
	  'Description: kinetic-theory closures for gas-solid flow (closures-c)' \
	  'Version: 0.1.0' \
	  'Requires.private: gsl' \
	  'Cflags: -I$${includedir}' \
	  'Libs: -L$${libdir} -lktc' \
	  'Libs.private: -lm' > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || { mv -f $@.tmp $@ && echo "wrote $@"; }

clean:
	rm -rf $(BUILD)/obj/ktc $(LIBA) $(LIBSO) $(PC) $(BUILD)/include/ktc

.PHONY: all clean headers
, := ,
