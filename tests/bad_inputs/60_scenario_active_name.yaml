# issue 23: the scenario to build (--config scenario=NAME, or scenario: in a --configfile) is a safe folder name
# expect: config key scenario: got 'a/../../b'
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-]
scenario: a/../../b
