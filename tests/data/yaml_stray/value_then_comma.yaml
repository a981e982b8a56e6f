{drive: ../drive_two_pulley.yaml, cases: []} ,
