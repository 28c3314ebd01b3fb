categories: [office]
categories: [kitchen]
