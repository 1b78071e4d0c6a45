# issue 27: a block shorter than one frame
# expect: config key targets.movies.block_s: got 0.1 s
# expect: allowed: from targets.movies.frame_interval_s = 0.25 s to half of tar
targets:
  movies: {block_s: 0.1}
