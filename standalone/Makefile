# standalone: riser1d, linked against closures-c (pkg-config ktc) and GSL.
TOP    := $(abspath ..)
BUILD  ?= $(TOP)/build
BUILD  := $(abspath $(BUILD))
SAN    ?= 0
CC     ?= cc
CFLAGS := -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wshadow -O2 -g -ffp-contract=off
ifeq ($(SAN),1)
CFLAGS += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
PKG    := PKG_CONFIG_PATH=$(BUILD)/lib/pkgconfig pkg-config
KTC_CFLAGS := $(shell $(PKG) --cflags ktc)
LIBS   := $(BUILD)/lib/libktc.a $(shell pkg-config --libs gsl) -lm
SRCS   := $(wildcard src/*.c)
OBJS   := $(patsubst src/%.c,$(BUILD)/obj/standalone/%.o,$(SRCS))
BIN    := $(BUILD)/bin/riser1d

all: $(BIN) tests

$(BUILD)/obj/standalone/%.o: src/%.c $(wildcard src/*.h) $(BUILD)/lib/libktc.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(KTC_CFLAGS) -c $< -o $@

$(BIN): $(OBJS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -o $@ $(OBJS) $(LIBS)

clean:
	rm -rf $(BUILD)/obj/standalone $(BIN)

.PHONY: all clean

# test program of tests/standalone (links the solver objects except main)
TEST_JAC := $(BUILD)/tests/standalone_test_jacobian
tests: $(TEST_JAC)
$(TEST_JAC): $(TOP)/tests/standalone/test_jacobian.c $(filter-out $(BUILD)/obj/standalone/main.o,$(OBJS))
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(KTC_CFLAGS) -Isrc $^ -o $@ $(LIBS)
.PHONY: tests
