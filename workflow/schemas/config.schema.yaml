$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Configuration of the replicate workflow (see config.yaml for the meaning, unit and
  source of every key).  Validated once, with defaults filled in, before any rule runs.
type: object
additionalProperties: false
definitions:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  # a run's shards: one job each; planning costs ~7 ms a shard, so 20000 took 141 s: 1000 at most
  posint: {type: integer, minimum: 1, maximum: 1000}
  # a list of values a figure sweeps: each value is one run (or curve), so a repeated value is refused
  # a swept list (Pe, levels): at most 256 values, each a run or a curve (issue 51: 1e5 values planned for
  # minutes before any message; 2000 took 10 s)
  pos_list: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, maxItems: 256, uniqueItems: true}
  # a list of per-value settings (one per entry of a pos_list): repeats allowed
  pos_values: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, maxItems: 256}
  run_role:
    type: object
    additionalProperties: false
    required: [run]
    properties: {run: {type: string}}
  dl_roles:
    type: object
    additionalProperties: false
    required: [rigid, fluct]
    properties: {rigid: {type: string}, fluct: {type: string}}
properties:
  seed: {type: integer, minimum: 0, default: 20260214}
  model:
    type: object
    additionalProperties: false
    default: {}
    properties:
      v_r_mm_s: {$ref: "#/definitions/pos", default: 1.74}  # v_r = 0 freezes every rod (D_r = v_r / (Pe l_r) = 0 too)
      l_r_mm: {$ref: "#/definitions/pos", default: 15.0}
      D_t_mm2_s: {type: ["number", "null"], minimum: 0, default: null}
      dt_s: {type: number, exclusiveMinimum: 0, maximum: 10, default: 0.005}
      sliding: {enum: [slide_excess, slide_all, project], default: slide_excess}
      wall_rule: {enum: [excess, zero_normal], default: excess}
      corner_normal: {enum: [vertex, per_wall], default: vertex}
      head_rule_realisation: {enum: [exact, single_correction], default: exact}
      body_rule: {enum: [redraw, none], default: redraw}
      dt_follows_length: {type: boolean, default: false}
      max_retries: {type: integer, minimum: 0, maximum: 10000, default: 100}
      length:
        type: object
        additionalProperties: false
        default: {}
        properties:
          D_l_mm2_s: {$ref: "#/definitions/nonneg", default: 3.6}
          l_min_mm: {$ref: "#/definitions/pos", default: 7.5}
          l_max_mm: {$ref: "#/definitions/pos", default: 22.5}
  chambers:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [shape]
      properties:
        # the allowed shapes are the shape modules' (replicate.shapes.SPECS), filled in by replicate.config
        shape: {type: string}
        size_mm: {$ref: "#/definitions/pos"}
        vertices:
          type: array
          minItems: 3
          items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      d_c_mm: {$ref: "#/definitions/pos", default: 3.0}
      sample_interval_s: {$ref: "#/definitions/pos", default: 1.0}
      contact_rule: {enum: [within_db, boundary_region, head_rule], default: within_db}
      stay_end_rule: {enum: [any_exit, min_exit], default: any_exit}
      min_exit_s: {$ref: "#/definitions/nonneg", default: 2.5}
      burn_in_s: {$ref: "#/definitions/nonneg", default: 200.0}
      tau_split_s: {$ref: "#/definitions/pos", default: 35.0}
      tau_fit: {enum: [ml, loglinear], default: ml}
      tau_bin_s: {$ref: "#/definitions/pos", default: 5.0}
      psi_fit: {enum: [moments, lsq], default: moments}
      psi_bin_rad: {type: number, exclusiveMinimum: 0, maximum: 1.0, default: 0.1}
      bootstrap_resamples: {type: integer, minimum: 100, maximum: 100000, default: 2000}
      stay_resamples: {type: integer, minimum: 100, maximum: 100000, default: 1000}
  experiments:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [chamber, Pe]
      properties:
        chamber: {type: string}
        Pe: {$ref: "#/definitions/pos"}
        v_r_mm_s: {$ref: "#/definitions/pos"}
        length_fluctuations: {type: boolean, default: false}
        n_shards: {$ref: "#/definitions/posint", default: 4}
        lanes: {type: integer, minimum: 1, maximum: 4096, default: 1}
        shard_duration_s: {$ref: "#/definitions/pos", default: 10000.0}
        record_interval_s: {$ref: "#/definitions/pos", default: 0.1}
  targets:
    # each figure's own entry targets.<name> is its module's CONFIG_SCHEMA (replicate.figures.<name>),
    # added here by replicate.checker.schema(): one place per figure
    type: object
    additionalProperties: false
    default: {}
    properties: {}
  scenarios: {type: object, additionalProperties: {type: string}, default: {}}
  choices:
    type: object
    default: {}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [key, what, paper, needs]
      properties:
        key: {type: string}
        what: {type: string}
        paper: {type: string}
        ask: {type: string}   # the question to the authors that would settle the choice (questions page)
        stated: {type: boolean}   # the paper states the value; varied to show its weight, not asked for
        needs: {enum: [runs, analysis]}
        variant: {type: string}
        values: {type: [array, object]}
        labels: {type: object, additionalProperties: {type: string}}
        also: {type: object}
        applies: {type: object}
        applies_min: {type: object, additionalProperties: {type: number}}
        search: {type: array, minItems: 1}
  compare_scenarios: {type: array, items: {type: string}, default: []}
  coarse_step:
    type: object
    additionalProperties: false
    default: {}
    properties:
      rods: {type: integer, minimum: 2, maximum: 4096, default: 32}
      duration_s: {$ref: "#/definitions/pos", default: 20000.0}
      resamples: {type: integer, minimum: 50, maximum: 100000, default: 400}
      chamber: {type: string, default: square40}
      Pe: {$ref: "#/definitions/pos_list", default: [8.0, 13.0, 20.0, 30.0]}
      Pe_main: {$ref: "#/definitions/pos", default: 13.0}
      level_s: {$ref: "#/definitions/pos", default: 37.0}
      fixed_sample_s: {$ref: "#/definitions/pos", default: 2.5}
      dt_s:
        type: object
        additionalProperties: false
        required: [low, high, steps]
        default: {low: 0.1, high: 4.0, steps: 20}
        properties:
          low: {$ref: "#/definitions/pos"}
          high: {$ref: "#/definitions/pos"}
          steps: {type: integer, minimum: 2, maximum: 200}
  sensitivity:
    type: object
    additionalProperties: false
    default: {}
    properties:
      Pe_main: {$ref: "#/definitions/pos", default: 13.0}
      Pe: {$ref: "#/definitions/pos_list", default: [13.0, 30.0, 60.0, 110.0, 200.0]}
      circle_Pe: {$ref: "#/definitions/pos", default: 9.5}
      circle_v_r_mm_s: {$ref: "#/definitions/pos", default: 1.25}
      n_shards: {$ref: "#/definitions/posint", default: 2}
      lanes: {type: integer, minimum: 1, maximum: 4096, default: 1}
      shard_duration_s: {$ref: "#/definitions/pos", default: 30000.0}
      fine_shard_duration_s: {$ref: "#/definitions/pos", default: 5000.0}
      circle_n_shards: {type: integer, minimum: 1, default: 4}
      circle_lanes: {type: integer, minimum: 1, maximum: 4096, default: 1}
      circle_shard_duration_s: {$ref: "#/definitions/pos", default: 5000.0}
      record_interval_s: {$ref: "#/definitions/pos", default: 0.1}
      scenarios: {type: [array, "null"], items: {type: string}, default: null}
  readings:
    type: object
    additionalProperties: false
    default: {}
    properties:
      screening:
        type: object
        additionalProperties: false
        default: {}
        properties:
          repeats: {type: integer, minimum: 1, maximum: 8, default: 2}
          lanes: {type: integer, minimum: 1, maximum: 4096, default: 4}
          shard_duration_s: {$ref: "#/definitions/pos", default: 10000.0}
          max_rel_se: {$ref: "#/definitions/pos", default: 0.05}
          topup_safety: {type: number, minimum: 1, default: 1.5}
          topup_max_rod_steps: {$ref: "#/definitions/pos", default: 4.0e+8}
          topup_max_lanes: {type: integer, minimum: 1, maximum: 65536, default: 2048}
          bootstrap_resamples: {type: integer, minimum: 50, maximum: 100000, default: 400}
      calibrated_score: {$ref: "#/definitions/pos", default: 2.0}
      refine:
        type: object
        additionalProperties: false
        default: {}
        properties:
          min_long_stays: {type: integer, minimum: 1, default: 300}
          max_rel_se_tau_b: {$ref: "#/definitions/pos", default: 0.10}
          safety: {type: number, minimum: 1, default: 1.5}
          min_lanes: {type: integer, minimum: 1, maximum: 4096, default: 4}
          max_lanes: {type: integer, minimum: 1, maximum: 4096, default: 128}
          shard_duration_s: {$ref: "#/definitions/pos", default: 10000.0}
      runs:
        type: object
        additionalProperties: false
        default: {}
        properties:
          Pe: {$ref: "#/definitions/pos_list", default: [6.5, 13.0, 30.0, 60.0, 120.0]}
          Pe_main: {$ref: "#/definitions/pos", default: 13.0}
          circle_Pe: {$ref: "#/definitions/pos", default: 9.5}
          circle_v_r_mm_s: {$ref: "#/definitions/pos", default: 1.25}
          frames_s: {$ref: "#/definitions/pos", default: 0.1}
      calibration: {type: array, items: {type: string}, minItems: 1, default: [S_tau_pe13, S_pe_at_37s]}
      validation: {type: array, items: {type: string}, default: []}
required: [chambers, experiments]
