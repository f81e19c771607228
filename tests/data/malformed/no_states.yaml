hds: 1
name: nothing
states: []
