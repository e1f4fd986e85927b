ACLOCAL_AMFLAGS = -I m4
AM_CFLAGS = -std=c11 $(WC_CFLAGS) $(GSL_CFLAGS) $(YAML_CFLAGS)
AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -DHAVE_INLINE -I$(top_srcdir)/src

ARFLAGS = cr
noinst_LIBRARIES = src/libwcfit.a
src_libwcfit_a_SOURCES = \
	src/error.c src/error.h \
	src/model.c src/model.h \
	src/assemble.c src/assemble.h \
	src/modes.c src/modes.h \
	src/frf.c src/frf.h \
	src/grid.c src/grid.h \
	src/peaks.c src/peaks.h \
	src/csv.c src/csv.h \
	src/file.c src/file.h \
	src/data.c src/data.h \
	src/gof.c src/gof.h \
	src/fit.c src/fit.h \
	src/sweep.c src/sweep.h \
	src/sweepfile.c src/sweepfile.h \
	src/sha256.c src/sha256.h \
	src/ride.c src/ride.h \
	src/cli.c src/cli.h \
	src/commands.c src/commands.h \
	src/cmd_fit.c \
	src/cmd_sweep.c \
	src/cmd_ride.c \
	src/transient.c src/transient.h \
	src/genmodel.c src/genmodel.h

WC_LIBS = src/libwcfit.a $(GSL_LIBS) $(YAML_LIBS) $(LIBS)

bin_PROGRAMS = src/wcfit
src_wcfit_SOURCES = src/main.c
src_wcfit_LDADD = $(WC_LIBS)

EXTRA_PROGRAMS = src/wcfit-bench
src_wcfit_bench_SOURCES = src/bench.c
src_wcfit_bench_LDADD = $(WC_LIBS)
CLEANFILES = src/wcfit-bench

dist_man_MANS = doc/wcfit.1

# ---- tests -----------------------------------------------------------
check_PROGRAMS = tests/check_wcfit
tests_check_wcfit_SOURCES = \
	tests/check_main.c tests/suites.h tests/testutil.c tests/testutil.h \
	tests/check_model.c tests/check_assemble.c tests/check_modes.c \
	tests/check_frf.c tests/check_peaks.c tests/check_grid.c \
	tests/check_data.c tests/check_gof.c tests/check_fit.c tests/check_sweep.c \
	tests/check_ride.c tests/check_transient.c \
	tests/check_paper.c tests/check_sha256.c tests/check_sweepfile.c
tests_check_wcfit_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
tests_check_wcfit_CPPFLAGS = $(AM_CPPFLAGS) -DTOP_SRCDIR='"$(abs_top_srcdir)"'
tests_check_wcfit_LDADD = $(WC_LIBS) $(CHECK_LIBS)

TESTS = tests/check_wcfit tests/cli.sh tests/bad_input.sh tests/fit.sh tests/sweep.sh tests/trust.sh \
	tests/ride.sh tests/plot.sh
AM_TESTS_ENVIRONMENT = \
	top_srcdir='$(abs_top_srcdir)'; top_builddir='$(abs_top_builddir)'; \
	WCFIT='$(abs_top_builddir)/src/wcfit'; \
	export top_srcdir top_builddir WCFIT;
EXTRA_DIST = tests/lib.sh tests/cli.sh tests/bad_input.sh tests/fit.sh tests/sweep.sh tests/trust.sh \
	tests/ride.sh tests/plot.sh tests/slurm.sh \
	tests/bad tests/models \
	tests/fuzz params data experiments scripts README.md doc/model.md .ci/run

DISTCHECK_CONFIGURE_FLAGS = --enable-werror

bench: src/wcfit-bench
	$(abs_top_srcdir)/scripts/bench --no-build
.PHONY: bench

# the paper's numbers beside wcfit's (scripts/reproduce)
reproduce: src/wcfit
	$(abs_top_srcdir)/scripts/reproduce $(abs_top_builddir)/src/wcfit
.PHONY: reproduce
