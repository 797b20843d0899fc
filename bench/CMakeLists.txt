# The ajar command-line program and the micro-benchmarks. No physics and no control law here.
