categories: [office
properties: {}
