<routes>
    <vType id="car" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="12" minGap="3" accel="1.2" decel="4" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="10" minGap="3" accel="1.3" decel="4" sigma="0.5"/>
    <flow id="f0" type="bus" begin="43200" end="46800" from="TW_T" to="T_TN" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f1" type="car" begin="43200" end="46800" from="TW_T" to="X_R1" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f2" type="car" begin="43200" end="46800" from="TW_T" to="X_R2" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f3" type="car" begin="43200" end="46800" from="TW_T" to="X_R3" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f4" type="car" begin="43200" end="46800" from="TW_T" to="X_R4" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f5" type="car" begin="43200" end="46800" from="TN_T" to="T_TW" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f6" type="car" begin="43200" end="46800" from="TN_T" to="X_R1" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f7" type="car" begin="43200" end="46800" from="TN_T" to="X_R2" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f8" type="car" begin="43200" end="46800" from="TN_T" to="X_R3" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f9" type="car" begin="43200" end="46800" from="TN_T" to="X_R4" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f10" type="car" begin="43200" end="46800" from="R1_X" to="T_TW" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f11" type="bus" begin="43200" end="46800" from="R1_X" to="T_TN" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f12" type="car" begin="43200" end="46800" from="R1_X" to="X_R2" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f13" type="car" begin="43200" end="46800" from="R1_X" to="X_R3" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f14" type="car" begin="43200" end="46800" from="R1_X" to="X_R4" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f15" type="car" begin="43200" end="46800" from="R2_X" to="T_TW" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f16" type="car" begin="43200" end="46800" from="R2_X" to="T_TN" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f17" type="car" begin="43200" end="46800" from="R2_X" to="X_R1" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f18" type="car" begin="43200" end="46800" from="R2_X" to="X_R3" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f19" type="car" begin="43200" end="46800" from="R2_X" to="X_R4" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f20" type="car" begin="43200" end="46800" from="R3_X" to="T_TW" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f21" type="car" begin="43200" end="46800" from="R3_X" to="T_TN" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f22" type="bus" begin="43200" end="46800" from="R3_X" to="X_R1" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f23" type="car" begin="43200" end="46800" from="R3_X" to="X_R2" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f24" type="car" begin="43200" end="46800" from="R3_X" to="X_R4" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f25" type="car" begin="43200" end="46800" from="R4_X" to="T_TW" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f26" type="car" begin="43200" end="46800" from="R4_X" to="T_TN" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f27" type="car" begin="43200" end="46800" from="R4_X" to="X_R1" vehsPerHour="42.7" departLane="best" departSpeed="max"/>
    <flow id="f28" type="car" begin="43200" end="46800" from="R4_X" to="X_R2" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
    <flow id="f29" type="car" begin="43200" end="46800" from="R4_X" to="X_R3" vehsPerHour="18.7" departLane="best" departSpeed="max"/>
</routes>
