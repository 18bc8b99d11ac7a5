# Set-up is two commands on a fresh Debian 12 machine (see README.md):
#   make paper   install what is missing, build, run the paper's job into outputs/paper/
#   make test    install what is missing, build, run the whole test suite
#   make package the .deb (cmake --install BUILD --prefix P installs by hand)
# And what CI (.ci/run) adds:
#   make test-install    the installed binary on its own, and the .deb
#   make test-sanitize   the whole suite again, built by clang with ASan + UBSan
#   make fuzz-smoke      a short bounded run of every libFuzzer target (FUZZ_SECONDS each)
#   make test-slurm      the sharded sweep on a real one-node Slurm cluster and GNU parallel
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60

.PHONY: all deps configure build paper city test test-install package test-sanitize fuzz-smoke \
        test-slurm bench clean format

all: build

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Only what the paper job runs: the binary and the drawing module it loads (not the tests).
paper: configure
	cmake --build $(BUILD) -j $(JOBS) --target loopscope
	$(BUILD)/cli/loopscope paper --out outputs/paper

# The bundled OpenStreetMap extract imported and run under Configs 4 and 6 (scripts/city.sh).
city: configure
	cmake --build $(BUILD) -j $(JOBS) --target loopscope
	bash scripts/city.sh $(BUILD)/cli/loopscope outputs/city

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# cmake --install into a temporary prefix, moved; the paper job from it with the source and
# build trees out of reach, the same bytes as the build tree's; the .deb and its Depends.
test-install: build
	bash tests/install/test-install.sh $(BUILD)

# The .deb (build/loopscope_<version>_<arch>.deb; README.md "Use the .deb").
package: build
	cd $(BUILD) && cpack -G DEB

# One clang build with ASan + UBSan serves both the sanitized suite and the fuzzers.
$(SANITIZE_BUILD)/CMakeCache.txt: | deps
	CC=clang CXX=clang++ cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DLOOPSCOPE_SANITIZE=ON -DLOOPSCOPE_FUZZ=ON -DLOOPSCOPE_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)

test-sanitize: deps $(SANITIZE_BUILD)/CMakeCache.txt
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ctest --output-on-failure -j $(JOBS)

fuzz-smoke: deps $(SANITIZE_BUILD)/CMakeCache.txt
	bash scripts/fuzz.sh $(FUZZ_SECONDS) $(SANITIZE_BUILD)

# scripts/slurm/ and the GNU parallel recipe of docs/sweep.md, run for real: a one-node Slurm
# cluster on localhost in a temporary folder, stopped again at the end (tests/slurm/test-slurm.sh).
test-slurm: configure
	cmake --build $(BUILD) -j $(JOBS) --target loopscope
	bash tests/slurm/test-slurm.sh $(BUILD)/cli/loopscope

# Every benchmark program; each prints its figures (docs/*.md say what they measure).
bench: build
	$(BUILD)/bench/sim_bench
	$(BUILD)/bench/replay_bench
	$(BUILD)/bench/charts_bench
	$(BUILD)/bench/frames_bench
	$(BUILD)/bench/video_bench --frames 120
	$(BUILD)/bench/city_bench
	$(BUILD)/bench/city_frames_bench --frames 30

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
