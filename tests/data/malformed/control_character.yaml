hds: 1
name: toy
