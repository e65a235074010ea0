# closures-c unit tests. `make run` builds against $(BUILD) and runs every test.
TOP   := $(abspath ../..)
BUILD ?= $(TOP)/build
BUILD := $(abspath $(BUILD))
SAN   ?= 0
CC    ?= cc
CFLAGS := -std=c11 -Wall -Wextra -O1 -g -D_DEFAULT_SOURCE -I$(BUILD)/include
ifeq ($(SAN),1)
CFLAGS += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
LIBS := $(BUILD)/lib/libktc.a $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas) -lm
TESTS := $(patsubst %.c,%,$(wildcard test_*.c))
BINS := $(addprefix $(BUILD)/tests/,$(TESTS))

all: $(BINS)

$(BUILD)/tests/%: %.c $(wildcard *.h) $(BUILD)/lib/libktc.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $< -o $@ $(LIBS)

run: all
	@rc=0; for t in $(BINS); do $$t || rc=1; done; exit $$rc

.PHONY: all run
