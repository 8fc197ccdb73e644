# Google Benchmark figures.
