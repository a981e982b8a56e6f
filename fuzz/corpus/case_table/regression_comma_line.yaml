# A case whose tension the tensioner cannot reach (the belt would have to
,# stretch beyond thel), between two good cases.
title: one bad case
drivehermal run: thyaml
settings: {losses: given,? duration:internal: 180 W}
