# Fuzz targets of closures-c and of the standalone case reader.
#   make                 libFuzzer build (clang -fsanitize=fuzzer,address,undefined)
#   make MODE=driver     replay-only build with a plain main() (any C compiler, ASan+UBSan)
# Binaries: $(BUILD)/fuzz/fuzz_closures, $(BUILD)/fuzz/fuzz_dict, $(BUILD)/fuzz/fuzz_riser
# (the case reader and the solver, closures-c compiled in).
TOP   := $(abspath ../..)
BUILD ?= $(TOP)/build
BUILD := $(abspath $(BUILD))
MODE  ?= libfuzzer
OUT   := $(BUILD)/fuzz$(if $(filter driver,$(MODE)),/driver)
SAN   := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
ifeq ($(MODE),libfuzzer)
CC     := clang
SANF   := -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
DRIVER :=
else
CC     ?= cc
SANF   := $(SAN)
DRIVER := driver.c
endif
CFLAGS := -std=c11 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -O1 -g -Wall -Wextra -ffp-contract=off
GSL_CFLAGS := $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS   := $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)

KTC_SRCS  := $(wildcard $(TOP)/closures-c/src/*.c)
KTC_HDRS  := $(wildcard $(TOP)/closures-c/include/ktc/*.h) $(wildcard $(TOP)/closures-c/src/*.h)
DICT_SRCS := $(TOP)/standalone/src/dict.c $(TOP)/standalone/src/case.c
DICT_HDRS := $(TOP)/standalone/src/dict.h $(TOP)/standalone/src/case.h $(TOP)/standalone/src/riser_case.h

# the solver's files: every file of standalone/src but the command line and
# the library API (so that a new file of the solver is fuzzed too)
RISER_SRCS := $(DICT_SRCS) $(filter-out %/main.c %/ktcriser.c %/dict.c %/case.c,$(wildcard $(TOP)/standalone/src/*.c))
RISER_HDRS := $(DICT_HDRS) $(wildcard $(TOP)/standalone/src/*.h) $(TOP)/standalone/src/riser_case.h

all: $(OUT)/fuzz_closures $(OUT)/fuzz_dict $(OUT)/fuzz_riser

$(OUT)/fuzz_closures: fuzz_closures.c $(TOP)/tests/c/ktc_calls.h $(KTC_SRCS) $(KTC_HDRS) $(DRIVER) Makefile
	@mkdir -p $(OUT)
	$(CC) $(CFLAGS) $(SANF) $(GSL_CFLAGS) -I$(TOP)/closures-c/include -I$(TOP)/closures-c/src \
	  -I$(TOP)/tests/c fuzz_closures.c $(KTC_SRCS) $(DRIVER) -o $@ $(GSL_LIBS) -lm

# the case reader needs closures-c's reduced-model table and the allocation
# layer (which wraps GSL's allocators)
DICT_DEPS := $(TOP)/closures-c/src/reduced.c $(TOP)/standalone/src/alloc.c
$(OUT)/fuzz_dict: fuzz_dict.c $(DICT_SRCS) $(DICT_HDRS) $(DICT_DEPS) $(DRIVER) Makefile
	@mkdir -p $(OUT)
	$(CC) $(CFLAGS) $(SANF) $(GSL_CFLAGS) -I$(TOP)/closures-c/include -I$(TOP)/standalone/src \
	  fuzz_dict.c $(DICT_SRCS) $(DICT_DEPS) $(DRIVER) -o $@ $(GSL_LIBS) -lm

$(OUT)/fuzz_riser: fuzz_riser.c $(RISER_SRCS) $(RISER_HDRS) $(KTC_SRCS) $(KTC_HDRS) $(DRIVER) Makefile
	@mkdir -p $(OUT)
	$(CC) $(CFLAGS) $(SANF) $(GSL_CFLAGS) -I$(TOP)/closures-c/include -I$(TOP)/closures-c/src \
	  -I$(TOP)/standalone/src fuzz_riser.c $(RISER_SRCS) $(KTC_SRCS) $(DRIVER) -o $@ $(GSL_LIBS) -lm

clean:
	rm -f $(OUT)/fuzz_closures $(OUT)/fuzz_dict $(OUT)/fuzz_riser

.PHONY: all clean
