name: {first: a}
cabinet: {depth: 0.5, width: 0.8, height: 0.4}
objects: []
