# The two commands a newcomer needs, and the steps behind them.
.PHONY: thesis test fmus bench python wheel sdist docs

# The thesis experiment: Table 5.2, the open questions and the report folder (report/).
thesis: fmus
	cargo run --release -p quadfmi -- thesis --questions

# Every test: Rust, then the Python tests with third-party FMI tools.
test:
	bash tests/run.sh

# Packs every FMU as FMI 2.0 and FMI 3.0 into dist/.
fmus:
	cargo run --release -p quadfmi-fmu-package -- --out dist

# The FMU-versus-native benchmark and the 1-versus-2-thread sweep.
bench: fmus
	cargo run --release -p quadfmi -- bench

# The Python package `quadfmi`, built (release) and installed into .venv.
python:
	bash tests/setup.sh
	bash python/install.sh

# The wheel for machines without the checkout (the package, the command, the FMUs; glibc 2.17),
# into dist/python/.
wheel:
	bash tests/setup.sh
	bash python/wheel.sh dist/python

# The source distribution (the whole workspace), into dist/python/.
sdist:
	bash tests/setup.sh
	.venv/bin/python -m build --sdist --no-isolation --outdir dist/python .

# The reference documentation: Rust into target/doc/, the Python package into target/doc/python/.
docs: python
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
	.venv/bin/python -W error -m pdoc --output-directory target/doc/python quadfmi
