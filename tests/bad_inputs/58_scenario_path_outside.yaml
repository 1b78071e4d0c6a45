# issue 23 (and 27, item 1): a scenario's file must lie inside the repository (the recorded commit pins it)
# expect: config key scenarios.outside: got '/etc/passwd'
# expect: allowed: a relative path inside the repository
scenarios: {outside: /etc/passwd}
