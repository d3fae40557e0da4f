name: t
plant: {motor: [
