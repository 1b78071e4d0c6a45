"""Thin adapter: the movies target's plot data -> each movie (mp4), its poster (PNG) and a JSON of
what was written, checked by reading the movie back."""
import json

from replicate import animation, simio
from replicate.drawings.movies import Plot
from replicate.figures import movies

data = Plot.from_arrays(simio.load_npz(snakemake.input.plotdata), source=snakemake.input.plotdata)
with open(snakemake.input.metrics) as fh:
    metrics = json.load(fh)
lines = []
for movie, mp4, poster, out in zip(
    snakemake.params.movies, snakemake.output.mp4, snakemake.output.poster, snakemake.output.meta
):
    exp = metrics["roles"][movie]
    meta = {
        "title": f"replicate {movie}",
        "comment": str(data.title[movie]),
        "git_commit": metrics["git_commit"],
        "config_hash": metrics["config_hash"],
        "experiment": exp,
        "seeds": json.dumps(
            [
                [s["experiment"], s["shard"], s["entropy"], s["spawn_key"]]
                for s in metrics["seeds"]
                if s["experiment"] == exp
            ]
        ),
    }
    info = animation.render(mp4, poster, movies.scene(data, movie), snakemake.params.fps, metadata=meta)
    frames, secs = animation.read_back(mp4)
    if frames != info["frames"]:
        raise RuntimeError(f"{mp4}: wrote {info['frames']} frames, ffmpeg reads back {frames}")
    info.update(
        movie=movie,
        read_back_frames=frames,
        read_back_s=secs,
        experiment=exp,
        git_commit=metrics["git_commit"],
        config_hash=metrics["config_hash"],
    )
    simio.save_json(out, info)
    lines.append(
        f"{movie}: {frames} frames, {secs:.2f} s at {info['fps']:g} fps; drawn in {info['draw_s']:.2f} s, "
        f"{info['total_s']:.2f} s in all"
    )
with open(snakemake.log[0], "w") as log:
    print("\n".join(lines), file=log)
