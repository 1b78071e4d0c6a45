rule render_movies:
    """Movies S4-S6 (H.264), their poster frames and what ffmpeg reads back (frames, duration), from
    the frames in the movies target's plot data (replicate.animation).  One job for the three: the
    drawing kernels load once, and each movie takes a few seconds."""
    input:
        plotdata="results/plotdata/movies.npz",
        metrics="results/metrics/movies.json",
        src=MOVIE_SRC,
    output:
        mp4=expand("results/movies/{movie}.mp4", movie=MOVIES),
        poster=expand("results/movies/{movie}.png", movie=MOVIES),
        meta=expand("results/movies/{movie}.json", movie=MOVIES),
    log:
        "results/logs/movies/render.log",
    benchmark:
        "results/benchmarks/movies/render.tsv"
    priority: 5  # ~20 s in one job: started as soon as its frames exist, not left for the end
    params:
        movies=MOVIES,
        fps=CFG["targets"]["movies"]["fps"],
    script:
        "../scripts/render_movie.py"
