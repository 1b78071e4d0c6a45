# issue 51: a name config.yaml declares cannot be pointed at another protocol by an override (the folder
# results/scenarios/bodylength_exit/ would hold another reading under the same name)
# expect: config key scenarios.bodylength_exit: got 'protocols/converged.yaml'
# expect: allowed: config.yaml's 'protocols/bodylength_exit.yaml'
# expect: declare 'protocols/converged.yaml' under a new name
scenarios: {bodylength_exit: protocols/converged.yaml}
