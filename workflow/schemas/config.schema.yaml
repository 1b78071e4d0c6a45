$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Configuration of the replicate workflow (see config.yaml for the meaning, unit and
  source of every key).  Validated once, with defaults filled in, before any rule runs.
type: object
additionalProperties: false
required: [seed]  # stated in config.yaml, its one home (issue 50)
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
  seed: {type: integer, minimum: 0}
  model:
    type: object
    additionalProperties: false
    default: {}
    required: [v_r_mm_s, l_r_mm, D_t_mm2_s, dt_s, sliding, wall_rule, corner_normal, head_rule_realisation, body_rule, dt_follows_length, max_retries]  # stated in config.yaml, their one home (issue 50)
    properties:
      v_r_mm_s: {$ref: "#/definitions/pos"}  # v_r = 0 freezes every rod (D_r = v_r / (Pe l_r) = 0 too)
      l_r_mm: {$ref: "#/definitions/pos"}
      D_t_mm2_s: {type: ["number", "null"], minimum: 0}
      dt_s: {type: number, exclusiveMinimum: 0, maximum: 10}
      sliding: {enum: [slide_excess, slide_all, project]}
      wall_rule: {enum: [excess, zero_normal]}
      corner_normal: {enum: [vertex, per_wall]}
      head_rule_realisation: {enum: [exact, single_correction]}
      body_rule: {enum: [redraw, none]}
      dt_follows_length: {type: boolean}
      max_retries: {type: integer, minimum: 0, maximum: 10000}
      length:
        type: object
        additionalProperties: false
        default: {}
        required: [D_l_mm2_s, l_min_mm, l_max_mm]  # stated in config.yaml, their one home (issue 50)
        properties:
          D_l_mm2_s: {$ref: "#/definitions/nonneg"}
          l_min_mm: {$ref: "#/definitions/pos"}
          l_max_mm: {$ref: "#/definitions/pos"}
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
    required: [d_c_mm, sample_interval_s, contact_rule, stay_end_rule, min_exit_s, burn_in_s, tau_split_s, tau_fit, tau_bin_s, psi_fit, psi_bin_rad, bootstrap_resamples, stay_resamples]  # stated in config.yaml, their one home (issue 50)
    properties:
      d_c_mm: {$ref: "#/definitions/pos"}
      sample_interval_s: {$ref: "#/definitions/pos"}
      contact_rule: {enum: [within_db, boundary_region, head_rule]}
      stay_end_rule: {enum: [any_exit, min_exit]}
      min_exit_s: {$ref: "#/definitions/nonneg"}
      burn_in_s: {$ref: "#/definitions/nonneg"}
      tau_split_s: {$ref: "#/definitions/pos"}
      tau_fit: {enum: [ml, loglinear]}
      tau_bin_s: {$ref: "#/definitions/pos"}
      psi_fit: {enum: [moments, lsq]}
      psi_bin_rad: {type: number, exclusiveMinimum: 0, maximum: 1.0}
      bootstrap_resamples: {type: integer, minimum: 100, maximum: 100000}
      stay_resamples: {type: integer, minimum: 100, maximum: 100000}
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
    required: [rods, duration_s, resamples, chamber, Pe, Pe_main, level_s, fixed_sample_s, dt_s]  # stated in config.yaml, their one home (issue 50)
    properties:
      rods: {type: integer, minimum: 2, maximum: 4096}
      duration_s: {$ref: "#/definitions/pos"}
      resamples: {type: integer, minimum: 50, maximum: 100000}
      chamber: {type: string}
      Pe: {$ref: "#/definitions/pos_list"}
      Pe_main: {$ref: "#/definitions/pos"}
      level_s: {$ref: "#/definitions/pos"}
      fixed_sample_s: {$ref: "#/definitions/pos"}
      dt_s:
        type: object
        additionalProperties: false
        required: [low, high, steps]
        properties:
          low: {$ref: "#/definitions/pos"}
          high: {$ref: "#/definitions/pos"}
          steps: {type: integer, minimum: 2, maximum: 200}
  sensitivity:
    type: object
    additionalProperties: false
    default: {}
    required: [Pe_main, Pe, circle_Pe, circle_v_r_mm_s, n_shards, lanes, shard_duration_s, fine_shard_duration_s, circle_n_shards, circle_lanes, circle_shard_duration_s, record_interval_s, scenarios]  # stated in config.yaml, their one home (issue 50)
    properties:
      Pe_main: {$ref: "#/definitions/pos"}
      Pe: {$ref: "#/definitions/pos_list"}
      circle_Pe: {$ref: "#/definitions/pos"}
      circle_v_r_mm_s: {$ref: "#/definitions/pos"}
      n_shards: {$ref: "#/definitions/posint"}
      lanes: {type: integer, minimum: 1, maximum: 4096}
      shard_duration_s: {$ref: "#/definitions/pos"}
      fine_shard_duration_s: {$ref: "#/definitions/pos"}
      circle_n_shards: {type: integer, minimum: 1}
      circle_lanes: {type: integer, minimum: 1, maximum: 4096}
      circle_shard_duration_s: {$ref: "#/definitions/pos"}
      record_interval_s: {$ref: "#/definitions/pos"}
      scenarios: {type: [array, "null"], items: {type: string}}
  readings:
    type: object
    additionalProperties: false
    default: {}
    required: [calibrated_score, calibration, validation]  # stated in config.yaml, their one home (issue 50)
    properties:
      screening:
        type: object
        additionalProperties: false
        default: {}
        required: [repeats, lanes, shard_duration_s, max_rel_se, topup_safety, topup_max_rod_steps, topup_max_lanes, bootstrap_resamples]  # stated in config.yaml, their one home (issue 50)
        properties:
          repeats: {type: integer, minimum: 1, maximum: 8}
          lanes: {type: integer, minimum: 1, maximum: 4096}
          shard_duration_s: {$ref: "#/definitions/pos"}
          max_rel_se: {$ref: "#/definitions/pos"}
          topup_safety: {type: number, minimum: 1}
          topup_max_rod_steps: {$ref: "#/definitions/pos"}
          topup_max_lanes: {type: integer, minimum: 1, maximum: 65536}
          bootstrap_resamples: {type: integer, minimum: 50, maximum: 100000}
      calibrated_score: {$ref: "#/definitions/pos"}
      refine:
        type: object
        additionalProperties: false
        default: {}
        required: [min_long_stays, max_rel_se_tau_b, safety, min_lanes, max_lanes, shard_duration_s]  # stated in config.yaml, their one home (issue 50)
        properties:
          min_long_stays: {type: integer, minimum: 1}
          max_rel_se_tau_b: {$ref: "#/definitions/pos"}
          safety: {type: number, minimum: 1}
          min_lanes: {type: integer, minimum: 1, maximum: 4096}
          max_lanes: {type: integer, minimum: 1, maximum: 4096}
          shard_duration_s: {$ref: "#/definitions/pos"}
      runs:
        type: object
        additionalProperties: false
        default: {}
        required: [Pe, Pe_main, circle_Pe, circle_v_r_mm_s, frames_s]  # stated in config.yaml, their one home (issue 50)
        properties:
          Pe: {$ref: "#/definitions/pos_list"}
          Pe_main: {$ref: "#/definitions/pos"}
          circle_Pe: {$ref: "#/definitions/pos"}
          circle_v_r_mm_s: {$ref: "#/definitions/pos"}
          frames_s: {$ref: "#/definitions/pos"}
      calibration: {type: array, items: {type: string}, minItems: 1}
      validation: {type: array, items: {type: string}}
required: [chambers, experiments]
