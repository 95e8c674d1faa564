object: {~: 1}
