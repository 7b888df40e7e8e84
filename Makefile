# illum: set-up, build, demo and tests in two commands on a fresh Debian 12 machine.
#   make demo   installs what is missing, builds, renders the shine figure
#   make test   installs what is missing, builds (the web page too), runs every test (ctest)
# Other targets: build, deps, web (the web page in build-web/site/, docs/web.md), asan
# (AddressSanitizer + UBSan build of the tests), fuzz (the libFuzzer harnesses, FUZZ_SECONDS
# each), bench, install (PREFIX=/usr/local), format (every C/C++ source through .clang-format;
# make test checks it), clean.

BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)

# Debian packages the project needs (build, tests, benchmarks, docs). Not python3-ipywidgets:
# Debian 12's 6.0 is older than its nbclient's widget protocol (docs/python.md).
PACKAGES = cmake make g++ pkg-config python3 \
  libglm-dev libembree-dev libtbb-dev libassimp-dev libcli11-dev \
  libstb-dev zlib1g-dev libgtest-dev libbenchmark-dev fonts-dejavu-core \
  libepoxy-dev libegl-dev libgl-dev libglu1-mesa-dev libegl-mesa0 libgl1-mesa-dri \
  libglfw3-dev libimgui-dev \
  xvfb xauth xdotool x11-utils assimp-testmodels povray hyperfine \
  libglut-dev imagemagick time clang-format emscripten nodejs chromium \
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest python3-matplotlib \
  python3-nbformat python3-nbclient python3-ipykernel
# npm for the web tests' node packages: Debian's nodejs has none (nodesource's brings its own).
PACKAGES += $(if $(shell command -v npm 2>/dev/null),,npm)

.PHONY: all deps build demo test asan bench install clean format web

all: build

# Installs the missing packages when run as root; otherwise prints the exact command.
deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing packages; run:"; echo "  sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	@./$(BUILD)/illum figure shine -o out/shine.png
	@echo "demo: the shine figure is at out/shine.png"

test: build web web/node_modules
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The web tests' node packages (playwright-core, three), exactly as web/package-lock.json pins
# them, in web/node_modules; again only when the lock file is newer.
web/node_modules: web/package-lock.json | deps
	@npm ci --prefix web --no-audit --no-fund
	@touch $@

# The web page (docs/web.md): the core and the OpenGL renderer compiled to WebAssembly by
# Debian's emscripten (NODE_PATH: its JavaScript modules), and the static site in
# build-web/site/. The ctests web.browser_* test it in chromium (docs/web.md).
web: deps
	@NODE_PATH=/usr/share/nodejs emcmake cmake -S web -B build-web -DCMAKE_BUILD_TYPE=Release >/dev/null
	@NODE_PATH=/usr/share/nodejs cmake --build build-web -j $(JOBS)
	@echo "web: the site is in build-web/site/ (python3 -m http.server -b 127.0.0.1 -d build-web/site)"

# The tests under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/.
asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DILLUM_SANITIZE=ON -DILLUM_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j $(JOBS)

bench: build
	@bash bench/compare_povray.sh $(BUILD)

# illum, libg3x.so, its headers and g3x.pc under PREFIX (default /usr/local): then
# `cc prog.c $$(pkg-config --cflags --libs g3x)` works without PKG_CONFIG_PATH.
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX) >/dev/null
	@echo "installed in $(PREFIX): bin/illum, lib/libg3x.so, include/g3x/, lib/pkgconfig/g3x.pc"

format: deps
	@bash tests/tools/check_format.sh . --fix

clean:
	rm -rf $(BUILD) build-asan build-fuzz build-web build-w out

# --- fuzzing (tests/fuzz/README.md) ---------------------------------------------------------
# make fuzz: libFuzzer harnesses built by clang-14 with ASan + UBSan in build-fuzz/, each run
# for FUZZ_SECONDS (default 600); crashes go to build-fuzz/crashes/<harness>/, the summary to
# build-fuzz/fuzz-summary.txt; fails when any harness found a crash, hang, OOM or leak.
# FUZZ_HARNESSES picks some; FUZZ_KEEP_GOING=1 restarts a harness after a finding.
FUZZ_PACKAGES = clang-14 libfuzzer-14-dev
FUZZ_SECONDS ?= 600
FUZZ_HARNESSES ?= fuzz_scene fuzz_scene_gen fuzz_scene_gl fuzz_mesh fuzz_image fuzz_g3x

.PHONY: fuzz
fuzz: deps
	@$(MAKE) --no-print-directory deps PACKAGES="$(FUZZ_PACKAGES)"
	@CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -C cmake/fuzz.cmake >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target $(FUZZ_HARNESSES)
	@bash tests/fuzz/run.sh build-fuzz $(FUZZ_SECONDS) $(FUZZ_HARNESSES)
