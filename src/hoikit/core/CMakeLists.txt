hoikit_library(core LAYER 0
  SOURCES error.cc check.cc logging.cc progress.cc parallel.cc atomic_file.cc input_file.cc
          error_stats.cc
          random.cc subprocess.cc
  EXTERNAL spdlog::spdlog fmt::fmt TBB::tbb)

hoikit_test(core
  SOURCES error_test.cc check_test.cc parallel_test.cc atomic_file_test.cc input_file_test.cc
          random_test.cc subprocess_test.cc
          error_stats_test.cc median_test.cc
  DEPS core testing)
