<routes>
    <vType id="car" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="12" minGap="3" accel="1.2" decel="4" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="10" minGap="3" accel="1.3" decel="4" sigma="0.5"/>
    <route id="through_e" edges="W_S1 S1_J1 J1_S2 S2_K K_E"/>
    <route id="through_w" edges="E_K K_S2 S2_J2 J2_S1 S1_W"/>
    <vehicle id="v0" type="bus" depart="61201.08" route="through_w" departLane="best"/>
    <trip id="v1" type="car" depart="61209.86" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v2" type="car" depart="61217.64" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v3" type="car" depart="61222.24" from="N_J1" to="J2_S" departLane="best"/>
    <vehicle id="v4" type="car" depart="61223.07" route="through_e" departLane="best"/>
    <trip id="v5" type="car" depart="61223.75" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v6" type="car" depart="61233.81" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v7" type="car" depart="61235.84" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v8" type="car" depart="61242.88" route="through_w" departLane="best"/>
    <trip id="v9" type="car" depart="61243.57" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v10" type="car" depart="61243.73" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v11" type="car" depart="61249.46" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v12" type="car" depart="61250.61" route="through_e" departLane="best"/>
    <trip id="v13" type="car" depart="61252.35" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v14" type="car" depart="61252.94" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v15" type="car" depart="61255.49" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v16" type="car" depart="61257.07" route="through_w" departLane="best"/>
    <trip id="v17" type="truck" depart="61257.57" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v18" type="car" depart="61259.50" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v19" type="car" depart="61264.41" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v20" type="car" depart="61281.40" route="through_e" departLane="best"/>
    <trip id="v21" type="car" depart="61286.45" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v22" type="car" depart="61290.84" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v23" type="car" depart="61300.14" from="KNb_K" to="J2_S" departLane="best"/>
    <vehicle id="v24" type="car" depart="61301.95" route="through_w" departLane="best"/>
    <trip id="v25" type="bus" depart="61302.12" from="KNb_K" to="K_KS" departLane="best"/>
    <trip id="v26" type="car" depart="61309.92" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v27" type="car" depart="61317.26" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v28" type="car" depart="61320.91" route="through_e" departLane="best"/>
    <trip id="v29" type="car" depart="61323.86" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v30" type="car" depart="61344.79" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v31" type="car" depart="61345.84" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v32" type="car" depart="61346.22" route="through_w" departLane="best"/>
    <trip id="v33" type="car" depart="61347.50" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v34" type="truck" depart="61355.04" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v35" type="car" depart="61364.57" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v36" type="car" depart="61373.76" route="through_e" departLane="best"/>
    <trip id="v37" type="car" depart="61387.28" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v38" type="car" depart="61410.84" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v39" type="car" depart="61414.07" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v40" type="car" depart="61426.42" route="through_w" departLane="best"/>
    <trip id="v41" type="car" depart="61434.97" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v42" type="car" depart="61437.90" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v43" type="car" depart="61438.00" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v44" type="car" depart="61440.08" route="through_e" departLane="best"/>
    <trip id="v45" type="car" depart="61442.73" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v46" type="car" depart="61453.17" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v47" type="car" depart="61457.07" from="N_J1" to="K_KS" departLane="best"/>
    <vehicle id="v48" type="car" depart="61460.15" route="through_w" departLane="best"/>
    <trip id="v49" type="car" depart="61461.57" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v50" type="bus" depart="61464.83" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v51" type="truck" depart="61465.38" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v52" type="car" depart="61465.47" route="through_e" departLane="best"/>
    <trip id="v53" type="car" depart="61470.48" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v54" type="car" depart="61471.40" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v55" type="car" depart="61471.87" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v56" type="car" depart="61475.18" route="through_w" departLane="best"/>
    <trip id="v57" type="car" depart="61483.07" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v58" type="car" depart="61492.77" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v59" type="car" depart="61498.11" from="N_J1" to="J2_S" departLane="best"/>
    <vehicle id="v60" type="car" depart="61500.73" route="through_e" departLane="best"/>
    <trip id="v61" type="car" depart="61501.47" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v62" type="car" depart="61502.46" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v63" type="car" depart="61505.13" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v64" type="car" depart="61509.64" route="through_w" departLane="best"/>
    <trip id="v65" type="car" depart="61512.05" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v66" type="car" depart="61512.53" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v67" type="car" depart="61514.80" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v68" type="truck" depart="61515.96" route="through_e" departLane="best"/>
    <trip id="v69" type="car" depart="61520.17" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v70" type="car" depart="61522.90" from="S_J2" to="J1_N" departLane="best"/>
    <trip id="v71" type="car" depart="61526.71" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v72" type="car" depart="61533.88" route="through_w" departLane="best"/>
    <trip id="v73" type="car" depart="61537.84" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v74" type="car" depart="61541.20" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v75" type="bus" depart="61579.78" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v76" type="car" depart="61586.92" route="through_e" departLane="best"/>
    <trip id="v77" type="car" depart="61595.38" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v78" type="car" depart="61602.29" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v79" type="car" depart="61605.41" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v80" type="car" depart="61613.76" route="through_w" departLane="best"/>
    <trip id="v81" type="car" depart="61615.00" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v82" type="car" depart="61621.58" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v83" type="car" depart="61623.51" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v84" type="car" depart="61628.27" route="through_e" departLane="best"/>
    <trip id="v85" type="truck" depart="61638.85" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v86" type="car" depart="61640.52" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v87" type="car" depart="61641.69" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v88" type="car" depart="61645.34" route="through_w" departLane="best"/>
    <trip id="v89" type="car" depart="61647.42" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v90" type="car" depart="61647.94" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v91" type="car" depart="61648.40" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v92" type="car" depart="61651.55" route="through_e" departLane="best"/>
    <trip id="v93" type="car" depart="61656.54" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v94" type="car" depart="61658.49" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v95" type="car" depart="61658.65" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v96" type="car" depart="61667.54" route="through_w" departLane="best"/>
    <trip id="v97" type="car" depart="61668.25" from="KS_K" to="J1_N" departLane="best"/>
    <trip id="v98" type="car" depart="61670.06" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v99" type="car" depart="61678.10" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v100" type="bus" depart="61686.35" route="through_e" departLane="best"/>
    <trip id="v101" type="car" depart="61691.56" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v102" type="truck" depart="61691.95" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v103" type="car" depart="61692.36" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v104" type="car" depart="61700.15" route="through_w" departLane="best"/>
    <trip id="v105" type="car" depart="61708.49" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v106" type="car" depart="61714.81" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v107" type="car" depart="61717.77" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v108" type="car" depart="61723.70" route="through_e" departLane="best"/>
    <trip id="v109" type="car" depart="61730.90" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v110" type="car" depart="61735.55" from="KNa_K" to="J1_N" departLane="best"/>
    <trip id="v111" type="car" depart="61737.16" from="N_J1" to="K_KNb" departLane="best"/>
    <vehicle id="v112" type="car" depart="61739.34" route="through_w" departLane="best"/>
    <trip id="v113" type="car" depart="61741.01" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v114" type="car" depart="61747.23" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v115" type="car" depart="61748.26" from="N_J1" to="K_KNa" departLane="best"/>
    <vehicle id="v116" type="car" depart="61752.44" route="through_e" departLane="best"/>
    <trip id="v117" type="car" depart="61757.32" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v118" type="car" depart="61762.09" from="KNb_K" to="K_KNa" departLane="best"/>
    <trip id="v119" type="truck" depart="61780.35" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v120" type="car" depart="61785.25" route="through_w" departLane="best"/>
    <trip id="v121" type="car" depart="61788.13" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v122" type="car" depart="61788.76" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v123" type="car" depart="61790.19" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v124" type="car" depart="61793.22" route="through_e" departLane="best"/>
    <trip id="v125" type="bus" depart="61796.63" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v126" type="car" depart="61801.39" from="N_J1" to="S1_W" departLane="best"/>
    <trip id="v127" type="car" depart="61811.96" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v128" type="car" depart="61812.28" route="through_w" departLane="best"/>
    <trip id="v129" type="car" depart="61815.68" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v130" type="car" depart="61823.21" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v131" type="car" depart="61823.49" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v132" type="car" depart="61825.78" route="through_e" departLane="best"/>
    <trip id="v133" type="car" depart="61831.48" from="N_J1" to="S1_W" departLane="best"/>
    <trip id="v134" type="car" depart="61832.36" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v135" type="car" depart="61838.02" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v136" type="truck" depart="61844.63" route="through_w" departLane="best"/>
    <trip id="v137" type="car" depart="61849.21" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v138" type="car" depart="61853.00" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v139" type="car" depart="61857.61" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v140" type="car" depart="61857.76" route="through_e" departLane="best"/>
    <trip id="v141" type="car" depart="61857.76" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v142" type="car" depart="61858.23" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v143" type="car" depart="61858.60" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v144" type="car" depart="61860.08" route="through_w" departLane="best"/>
    <trip id="v145" type="car" depart="61865.37" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v146" type="car" depart="61874.65" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v147" type="car" depart="61875.03" from="KNb_K" to="K_KS" departLane="best"/>
    <vehicle id="v148" type="car" depart="61886.22" route="through_e" departLane="best"/>
    <trip id="v149" type="car" depart="61888.00" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v150" type="bus" depart="61888.56" from="KS_K" to="J2_S" departLane="best"/>
    <trip id="v151" type="car" depart="61889.72" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v152" type="car" depart="61890.54" route="through_w" departLane="best"/>
    <trip id="v153" type="truck" depart="61898.10" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v154" type="car" depart="61898.50" from="KNa_K" to="S1_W" departLane="best"/>
    <trip id="v155" type="car" depart="61898.87" from="S_J2" to="K_E" departLane="best"/>
    <vehicle id="v156" type="car" depart="61900.59" route="through_e" departLane="best"/>
    <trip id="v157" type="car" depart="61902.39" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v158" type="car" depart="61903.74" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v159" type="car" depart="61908.71" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v160" type="car" depart="61910.05" route="through_w" departLane="best"/>
    <trip id="v161" type="car" depart="61913.61" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v162" type="car" depart="61914.65" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v163" type="car" depart="61915.77" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v164" type="car" depart="61917.47" route="through_e" departLane="best"/>
    <trip id="v165" type="car" depart="61917.49" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v166" type="car" depart="61918.26" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v167" type="car" depart="61918.72" from="KNa_K" to="K_E" departLane="best"/>
    <vehicle id="v168" type="car" depart="61918.84" route="through_w" departLane="best"/>
    <trip id="v169" type="car" depart="61927.81" from="S_J2" to="K_KNb" departLane="best"/>
    <trip id="v170" type="truck" depart="61945.30" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v171" type="car" depart="61960.99" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v172" type="car" depart="61964.01" route="through_e" departLane="best"/>
    <trip id="v173" type="car" depart="61979.50" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v174" type="car" depart="61981.44" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v175" type="bus" depart="61992.84" from="S_J2" to="K_KNa" departLane="best"/>
    <vehicle id="v176" type="car" depart="62000.83" route="through_w" departLane="best"/>
    <trip id="v177" type="car" depart="62001.12" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v178" type="car" depart="62002.05" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v179" type="car" depart="62011.18" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v180" type="car" depart="62012.37" route="through_e" departLane="best"/>
    <trip id="v181" type="car" depart="62013.13" from="KNa_K" to="J1_N" departLane="best"/>
    <trip id="v182" type="car" depart="62014.80" from="S_J2" to="K_KNb" departLane="best"/>
    <trip id="v183" type="car" depart="62015.40" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v184" type="car" depart="62017.77" route="through_w" departLane="best"/>
    <trip id="v185" type="car" depart="62024.95" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v186" type="car" depart="62030.31" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v187" type="truck" depart="62031.32" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v188" type="car" depart="62032.94" route="through_e" departLane="best"/>
    <trip id="v189" type="car" depart="62036.32" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v190" type="car" depart="62036.54" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v191" type="car" depart="62060.20" from="KS_K" to="K_KNb" departLane="best"/>
    <vehicle id="v192" type="car" depart="62061.73" route="through_w" departLane="best"/>
    <trip id="v193" type="car" depart="62062.23" from="KNa_K" to="J1_N" departLane="best"/>
    <trip id="v194" type="car" depart="62070.03" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v195" type="car" depart="62070.85" from="S_J2" to="K_KNa" departLane="best"/>
    <vehicle id="v196" type="car" depart="62076.86" route="through_e" departLane="best"/>
    <trip id="v197" type="car" depart="62084.44" from="KNb_K" to="S1_W" departLane="best"/>
    <trip id="v198" type="car" depart="62087.06" from="KNa_K" to="J1_N" departLane="best"/>
    <trip id="v199" type="car" depart="62089.73" from="KNb_K" to="S1_W" departLane="best"/>
    <vehicle id="v200" type="bus" depart="62090.23" route="through_w" departLane="best"/>
    <trip id="v201" type="car" depart="62090.43" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v202" type="car" depart="62094.81" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v203" type="car" depart="62108.29" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v204" type="truck" depart="62122.14" route="through_e" departLane="best"/>
    <trip id="v205" type="car" depart="62129.27" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v206" type="car" depart="62129.79" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v207" type="car" depart="62131.91" from="KNb_K" to="J2_S" departLane="best"/>
    <vehicle id="v208" type="car" depart="62134.38" route="through_w" departLane="best"/>
    <trip id="v209" type="car" depart="62142.71" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v210" type="car" depart="62152.87" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v211" type="car" depart="62152.90" from="KNa_K" to="K_KS" departLane="best"/>
    <vehicle id="v212" type="car" depart="62156.55" route="through_e" departLane="best"/>
    <trip id="v213" type="car" depart="62158.07" from="KS_K" to="J2_S" departLane="best"/>
    <trip id="v214" type="car" depart="62171.23" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v215" type="car" depart="62171.41" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v216" type="car" depart="62174.30" route="through_w" departLane="best"/>
    <trip id="v217" type="car" depart="62174.33" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v218" type="car" depart="62176.34" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v219" type="car" depart="62178.19" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v220" type="car" depart="62185.43" route="through_e" departLane="best"/>
    <trip id="v221" type="truck" depart="62185.86" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v222" type="car" depart="62187.15" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v223" type="car" depart="62197.64" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v224" type="car" depart="62208.30" route="through_w" departLane="best"/>
    <trip id="v225" type="bus" depart="62211.14" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v226" type="car" depart="62214.58" from="KNa_K" to="S1_W" departLane="best"/>
    <trip id="v227" type="car" depart="62232.37" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v228" type="car" depart="62237.99" route="through_e" departLane="best"/>
    <trip id="v229" type="car" depart="62238.32" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v230" type="car" depart="62243.43" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v231" type="car" depart="62253.91" from="KNa_K" to="S1_W" departLane="best"/>
    <vehicle id="v232" type="car" depart="62256.27" route="through_w" departLane="best"/>
    <trip id="v233" type="car" depart="62258.13" from="S_J2" to="J1_N" departLane="best"/>
    <trip id="v234" type="car" depart="62258.67" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v235" type="car" depart="62259.71" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v236" type="car" depart="62264.47" route="through_e" departLane="best"/>
    <trip id="v237" type="car" depart="62265.34" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v238" type="truck" depart="62274.63" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v239" type="car" depart="62275.31" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v240" type="car" depart="62278.96" route="through_w" departLane="best"/>
    <trip id="v241" type="car" depart="62291.52" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v242" type="car" depart="62303.43" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v243" type="car" depart="62311.89" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v244" type="car" depart="62316.87" route="through_e" departLane="best"/>
    <trip id="v245" type="car" depart="62325.34" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v246" type="car" depart="62337.40" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v247" type="car" depart="62337.62" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v248" type="car" depart="62338.40" route="through_w" departLane="best"/>
    <trip id="v249" type="car" depart="62341.85" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v250" type="bus" depart="62344.86" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v251" type="car" depart="62350.85" from="KS_K" to="J1_N" departLane="best"/>
    <vehicle id="v252" type="car" depart="62358.73" route="through_e" departLane="best"/>
    <trip id="v253" type="car" depart="62360.23" from="KNb_K" to="K_KNa" departLane="best"/>
    <trip id="v254" type="car" depart="62360.86" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v255" type="truck" depart="62362.51" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v256" type="car" depart="62362.99" route="through_w" departLane="best"/>
    <trip id="v257" type="car" depart="62366.93" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v258" type="car" depart="62371.96" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v259" type="car" depart="62373.18" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v260" type="car" depart="62376.65" route="through_e" departLane="best"/>
    <trip id="v261" type="car" depart="62380.74" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v262" type="car" depart="62387.62" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v263" type="car" depart="62394.53" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v264" type="car" depart="62403.52" route="through_w" departLane="best"/>
    <trip id="v265" type="car" depart="62410.02" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v266" type="car" depart="62416.48" from="KNa_K" to="S1_W" departLane="best"/>
    <trip id="v267" type="car" depart="62425.17" from="N_J1" to="K_KS" departLane="best"/>
    <vehicle id="v268" type="car" depart="62430.27" route="through_e" departLane="best"/>
    <trip id="v269" type="car" depart="62439.46" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v270" type="car" depart="62439.52" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v271" type="car" depart="62462.00" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v272" type="truck" depart="62466.55" route="through_w" departLane="best"/>
    <trip id="v273" type="car" depart="62469.88" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v274" type="car" depart="62473.24" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v275" type="bus" depart="62479.26" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v276" type="car" depart="62480.29" route="through_e" departLane="best"/>
    <trip id="v277" type="car" depart="62480.73" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v278" type="car" depart="62481.26" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v279" type="car" depart="62482.91" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v280" type="car" depart="62488.06" route="through_w" departLane="best"/>
    <trip id="v281" type="car" depart="62499.50" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v282" type="car" depart="62504.31" from="KS_K" to="J1_N" departLane="best"/>
    <trip id="v283" type="car" depart="62506.16" from="N_J1" to="K_KNa" departLane="best"/>
    <vehicle id="v284" type="car" depart="62513.49" route="through_e" departLane="best"/>
    <trip id="v285" type="car" depart="62514.17" from="S_J2" to="K_KNb" departLane="best"/>
    <trip id="v286" type="car" depart="62514.40" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v287" type="car" depart="62517.89" from="KNb_K" to="K_KS" departLane="best"/>
    <vehicle id="v288" type="car" depart="62527.76" route="through_w" departLane="best"/>
    <trip id="v289" type="truck" depart="62529.86" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v290" type="car" depart="62535.58" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v291" type="car" depart="62540.07" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v292" type="car" depart="62548.59" route="through_e" departLane="best"/>
    <trip id="v293" type="car" depart="62552.31" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v294" type="car" depart="62556.14" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v295" type="car" depart="62558.87" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v296" type="car" depart="62562.13" route="through_w" departLane="best"/>
    <trip id="v297" type="car" depart="62566.15" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v298" type="car" depart="62570.77" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v299" type="car" depart="62571.25" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v300" type="bus" depart="62574.53" route="through_e" departLane="best"/>
    <trip id="v301" type="car" depart="62578.22" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v302" type="car" depart="62581.24" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v303" type="car" depart="62586.55" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v304" type="car" depart="62589.11" route="through_w" departLane="best"/>
    <trip id="v305" type="car" depart="62594.26" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v306" type="truck" depart="62595.63" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v307" type="car" depart="62597.04" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v308" type="car" depart="62600.12" route="through_e" departLane="best"/>
    <trip id="v309" type="car" depart="62608.66" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v310" type="car" depart="62608.97" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v311" type="car" depart="62609.83" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v312" type="car" depart="62610.03" route="through_w" departLane="best"/>
    <trip id="v313" type="car" depart="62619.07" from="N_J1" to="S1_W" departLane="best"/>
    <trip id="v314" type="car" depart="62620.78" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v315" type="car" depart="62622.05" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v316" type="car" depart="62622.33" route="through_e" departLane="best"/>
    <trip id="v317" type="car" depart="62624.01" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v318" type="car" depart="62628.31" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v319" type="car" depart="62634.01" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v320" type="car" depart="62634.52" route="through_w" departLane="best"/>
    <trip id="v321" type="car" depart="62642.68" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v322" type="car" depart="62652.21" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v323" type="truck" depart="62656.39" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v324" type="car" depart="62660.10" route="through_e" departLane="best"/>
    <trip id="v325" type="bus" depart="62663.44" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v326" type="car" depart="62663.81" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v327" type="car" depart="62665.01" from="KS_K" to="J2_S" departLane="best"/>
    <vehicle id="v328" type="car" depart="62673.31" route="through_w" departLane="best"/>
    <trip id="v329" type="car" depart="62686.43" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v330" type="car" depart="62690.24" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v331" type="car" depart="62692.76" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v332" type="car" depart="62695.38" route="through_e" departLane="best"/>
    <trip id="v333" type="car" depart="62695.58" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v334" type="car" depart="62701.83" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v335" type="car" depart="62702.81" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v336" type="car" depart="62710.68" route="through_w" departLane="best"/>
    <trip id="v337" type="car" depart="62711.71" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v338" type="car" depart="62715.16" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v339" type="car" depart="62721.46" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v340" type="truck" depart="62721.67" route="through_e" departLane="best"/>
    <trip id="v341" type="car" depart="62725.45" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v342" type="car" depart="62726.78" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v343" type="car" depart="62728.62" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v344" type="car" depart="62730.82" route="through_w" departLane="best"/>
    <trip id="v345" type="car" depart="62733.08" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v346" type="car" depart="62736.20" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v347" type="car" depart="62737.05" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v348" type="car" depart="62740.89" route="through_e" departLane="best"/>
    <trip id="v349" type="car" depart="62742.74" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v350" type="bus" depart="62743.42" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v351" type="car" depart="62745.73" from="N_J1" to="K_E" departLane="best"/>
    <vehicle id="v352" type="car" depart="62747.19" route="through_w" departLane="best"/>
    <trip id="v353" type="car" depart="62749.08" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v354" type="car" depart="62752.08" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v355" type="car" depart="62756.15" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v356" type="car" depart="62762.01" route="through_e" departLane="best"/>
    <trip id="v357" type="truck" depart="62767.58" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v358" type="car" depart="62777.90" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v359" type="car" depart="62780.65" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v360" type="car" depart="62781.22" route="through_w" departLane="best"/>
    <trip id="v361" type="car" depart="62782.92" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v362" type="car" depart="62785.36" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v363" type="car" depart="62793.91" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v364" type="car" depart="62812.29" route="through_e" departLane="best"/>
    <trip id="v365" type="car" depart="62821.22" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v366" type="car" depart="62823.77" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v367" type="car" depart="62827.52" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v368" type="car" depart="62832.69" route="through_w" departLane="best"/>
    <trip id="v369" type="car" depart="62843.68" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v370" type="car" depart="62851.90" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v371" type="car" depart="62854.83" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v372" type="car" depart="62856.16" route="through_e" departLane="best"/>
    <trip id="v373" type="car" depart="62857.28" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v374" type="truck" depart="62866.32" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v375" type="bus" depart="62871.75" from="KNa_K" to="S1_W" departLane="best"/>
    <vehicle id="v376" type="car" depart="62873.97" route="through_w" departLane="best"/>
    <trip id="v377" type="car" depart="62880.00" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v378" type="car" depart="62880.42" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v379" type="car" depart="62890.77" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v380" type="car" depart="62891.37" route="through_e" departLane="best"/>
    <trip id="v381" type="car" depart="62900.28" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v382" type="car" depart="62900.88" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v383" type="car" depart="62901.42" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v384" type="car" depart="62903.53" route="through_w" departLane="best"/>
    <trip id="v385" type="car" depart="62911.53" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v386" type="car" depart="62913.23" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v387" type="car" depart="62913.40" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v388" type="car" depart="62914.13" route="through_e" departLane="best"/>
    <trip id="v389" type="car" depart="62914.20" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v390" type="car" depart="62915.72" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v391" type="truck" depart="62925.75" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v392" type="car" depart="62927.96" route="through_w" departLane="best"/>
    <trip id="v393" type="car" depart="62932.54" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v394" type="car" depart="62938.83" from="KS_K" to="J1_N" departLane="best"/>
    <trip id="v395" type="car" depart="62944.20" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v396" type="car" depart="62944.25" route="through_e" departLane="best"/>
    <trip id="v397" type="car" depart="62946.46" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v398" type="car" depart="62947.93" from="KNa_K" to="S1_W" departLane="best"/>
    <trip id="v399" type="car" depart="62949.01" from="KNb_K" to="K_KS" departLane="best"/>
    <vehicle id="v400" type="bus" depart="62951.47" route="through_w" departLane="best"/>
    <trip id="v401" type="car" depart="62959.85" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v402" type="car" depart="62959.86" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v403" type="car" depart="62979.12" from="KNa_K" to="J2_S" departLane="best"/>
    <vehicle id="v404" type="car" depart="62984.24" route="through_e" departLane="best"/>
    <trip id="v405" type="car" depart="62987.66" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v406" type="car" depart="62990.72" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v407" type="car" depart="62996.43" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v408" type="truck" depart="62999.62" route="through_w" departLane="best"/>
    <trip id="v409" type="car" depart="62999.90" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v410" type="car" depart="63003.38" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v411" type="car" depart="63013.24" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v412" type="car" depart="63021.50" route="through_e" departLane="best"/>
    <trip id="v413" type="car" depart="63026.89" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v414" type="car" depart="63029.03" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v415" type="car" depart="63036.32" from="N_J1" to="K_E" departLane="best"/>
    <vehicle id="v416" type="car" depart="63038.54" route="through_w" departLane="best"/>
    <trip id="v417" type="car" depart="63043.74" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v418" type="car" depart="63043.83" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v419" type="car" depart="63045.93" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v420" type="car" depart="63054.58" route="through_e" departLane="best"/>
    <trip id="v421" type="car" depart="63060.61" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v422" type="car" depart="63071.40" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v423" type="car" depart="63072.09" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v424" type="car" depart="63084.37" route="through_w" departLane="best"/>
    <trip id="v425" type="bus" depart="63086.03" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v426" type="car" depart="63091.28" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v427" type="car" depart="63093.68" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v428" type="car" depart="63094.20" route="through_e" departLane="best"/>
    <trip id="v429" type="car" depart="63100.15" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v430" type="car" depart="63101.82" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v431" type="car" depart="63105.52" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v432" type="car" depart="63112.38" route="through_w" departLane="best"/>
    <trip id="v433" type="car" depart="63115.78" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v434" type="car" depart="63123.23" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v435" type="car" depart="63129.24" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v436" type="car" depart="63140.16" route="through_e" departLane="best"/>
    <trip id="v437" type="car" depart="63149.08" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v438" type="car" depart="63149.26" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v439" type="car" depart="63157.05" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v440" type="car" depart="63164.70" route="through_w" departLane="best"/>
    <trip id="v441" type="car" depart="63176.69" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v442" type="truck" depart="63183.76" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v443" type="car" depart="63189.40" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v444" type="car" depart="63194.73" route="through_e" departLane="best"/>
    <trip id="v445" type="car" depart="63204.61" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v446" type="car" depart="63207.89" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v447" type="car" depart="63209.80" from="S_J2" to="J1_N" departLane="best"/>
    <vehicle id="v448" type="car" depart="63217.71" route="through_w" departLane="best"/>
    <trip id="v449" type="car" depart="63221.04" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v450" type="bus" depart="63221.71" from="S_J2" to="S1_W" departLane="best"/>
    <trip id="v451" type="car" depart="63224.03" from="KNa_K" to="K_E" departLane="best"/>
    <vehicle id="v452" type="car" depart="63228.28" route="through_e" departLane="best"/>
    <trip id="v453" type="car" depart="63230.88" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v454" type="car" depart="63231.89" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v455" type="car" depart="63236.72" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v456" type="car" depart="63236.79" route="through_w" departLane="best"/>
    <trip id="v457" type="car" depart="63237.97" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v458" type="car" depart="63245.46" from="KNb_K" to="K_KS" departLane="best"/>
    <trip id="v459" type="truck" depart="63245.49" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v460" type="car" depart="63248.49" route="through_e" departLane="best"/>
    <trip id="v461" type="car" depart="63253.55" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v462" type="car" depart="63254.47" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v463" type="car" depart="63257.02" from="KS_K" to="K_KNa" departLane="best"/>
    <vehicle id="v464" type="car" depart="63257.51" route="through_w" departLane="best"/>
    <trip id="v465" type="car" depart="63267.76" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v466" type="car" depart="63267.88" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v467" type="car" depart="63268.40" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v468" type="car" depart="63271.94" route="through_e" departLane="best"/>
    <trip id="v469" type="car" depart="63272.60" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v470" type="car" depart="63275.11" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v471" type="car" depart="63276.87" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v472" type="car" depart="63277.91" route="through_w" departLane="best"/>
    <trip id="v473" type="car" depart="63279.68" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v474" type="car" depart="63282.01" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v475" type="bus" depart="63283.53" from="KNb_K" to="J2_S" departLane="best"/>
    <vehicle id="v476" type="truck" depart="63287.89" route="through_e" departLane="best"/>
    <trip id="v477" type="car" depart="63289.20" from="S_J2" to="K_KS" departLane="best"/>
    <trip id="v478" type="car" depart="63294.85" from="S_J2" to="S1_W" departLane="best"/>
    <trip id="v479" type="car" depart="63299.95" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v480" type="car" depart="63305.94" route="through_w" departLane="best"/>
    <trip id="v481" type="car" depart="63307.73" from="KNb_K" to="S1_W" departLane="best"/>
    <trip id="v482" type="car" depart="63310.04" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v483" type="car" depart="63310.55" from="S_J2" to="S1_W" departLane="best"/>
    <vehicle id="v484" type="car" depart="63310.68" route="through_e" departLane="best"/>
    <trip id="v485" type="car" depart="63310.96" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v486" type="car" depart="63318.17" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v487" type="car" depart="63318.72" from="KNb_K" to="K_KNa" departLane="best"/>
    <vehicle id="v488" type="car" depart="63323.53" route="through_w" departLane="best"/>
    <trip id="v489" type="car" depart="63323.86" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v490" type="car" depart="63330.85" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v491" type="car" depart="63332.51" from="S_J2" to="J1_N" departLane="best"/>
    <vehicle id="v492" type="car" depart="63338.13" route="through_e" departLane="best"/>
    <trip id="v493" type="truck" depart="63339.48" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v494" type="car" depart="63339.75" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v495" type="car" depart="63344.00" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v496" type="car" depart="63350.44" route="through_w" departLane="best"/>
    <trip id="v497" type="car" depart="63365.99" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v498" type="car" depart="63368.06" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v499" type="car" depart="63370.26" from="KS_K" to="S1_W" departLane="best"/>
    <vehicle id="v500" type="bus" depart="63373.93" route="through_e" departLane="best"/>
    <trip id="v501" type="car" depart="63383.89" from="KS_K" to="K_KNb" departLane="best"/>
    <trip id="v502" type="car" depart="63384.09" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v503" type="car" depart="63396.39" from="KNb_K" to="K_KS" departLane="best"/>
    <vehicle id="v504" type="car" depart="63398.87" route="through_w" departLane="best"/>
    <trip id="v505" type="car" depart="63400.23" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v506" type="car" depart="63400.82" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v507" type="car" depart="63404.43" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v508" type="car" depart="63410.97" route="through_e" departLane="best"/>
    <trip id="v509" type="car" depart="63411.13" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v510" type="truck" depart="63411.74" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v511" type="car" depart="63415.39" from="KNb_K" to="J2_S" departLane="best"/>
    <vehicle id="v512" type="car" depart="63418.47" route="through_w" departLane="best"/>
    <trip id="v513" type="car" depart="63432.77" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v514" type="car" depart="63435.27" from="KS_K" to="J1_N" departLane="best"/>
    <trip id="v515" type="car" depart="63443.47" from="N_J1" to="K_KNb" departLane="best"/>
    <vehicle id="v516" type="car" depart="63445.02" route="through_e" departLane="best"/>
    <trip id="v517" type="car" depart="63446.05" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v518" type="car" depart="63449.79" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v519" type="car" depart="63455.42" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v520" type="car" depart="63462.45" route="through_w" departLane="best"/>
    <trip id="v521" type="car" depart="63464.79" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v522" type="car" depart="63473.37" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v523" type="car" depart="63482.65" from="E_K" to="J1_N" departLane="best"/>
    <vehicle id="v524" type="car" depart="63490.62" route="through_e" departLane="best"/>
    <trip id="v525" type="bus" depart="63493.06" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v526" type="car" depart="63494.72" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v527" type="truck" depart="63517.34" from="KS_K" to="J1_N" departLane="best"/>
    <vehicle id="v528" type="car" depart="63519.12" route="through_w" departLane="best"/>
    <trip id="v529" type="car" depart="63525.65" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v530" type="car" depart="63525.76" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v531" type="car" depart="63529.88" from="S_J2" to="K_KNa" departLane="best"/>
    <vehicle id="v532" type="car" depart="63540.71" route="through_e" departLane="best"/>
    <trip id="v533" type="car" depart="63541.65" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v534" type="car" depart="63542.76" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v535" type="car" depart="63548.46" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v536" type="car" depart="63549.41" route="through_w" departLane="best"/>
    <trip id="v537" type="car" depart="63550.99" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v538" type="car" depart="63558.44" from="S_J2" to="K_KS" departLane="best"/>
    <trip id="v539" type="car" depart="63564.85" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v540" type="car" depart="63568.74" route="through_e" departLane="best"/>
    <trip id="v541" type="car" depart="63577.00" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v542" type="car" depart="63589.26" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v543" type="car" depart="63590.91" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v544" type="truck" depart="63597.40" route="through_w" departLane="best"/>
    <trip id="v545" type="car" depart="63604.40" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v546" type="car" depart="63607.42" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v547" type="car" depart="63609.13" from="KNa_K" to="K_E" departLane="best"/>
    <vehicle id="v548" type="car" depart="63612.22" route="through_e" departLane="best"/>
    <trip id="v549" type="car" depart="63614.25" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v550" type="bus" depart="63616.14" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v551" type="car" depart="63618.85" from="W_S1" to="K_E" departLane="best"/>
    <vehicle id="v552" type="car" depart="63619.18" route="through_w" departLane="best"/>
    <trip id="v553" type="car" depart="63621.10" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v554" type="car" depart="63624.09" from="N_J1" to="J2_S" departLane="best"/>
    <trip id="v555" type="car" depart="63625.44" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v556" type="car" depart="63629.28" route="through_e" departLane="best"/>
    <trip id="v557" type="car" depart="63632.76" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v558" type="car" depart="63635.78" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v559" type="car" depart="63640.08" from="KNa_K" to="K_KS" departLane="best"/>
    <vehicle id="v560" type="car" depart="63650.47" route="through_w" departLane="best"/>
    <trip id="v561" type="truck" depart="63662.58" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v562" type="car" depart="63667.95" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v563" type="car" depart="63674.69" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v564" type="car" depart="63676.49" route="through_e" departLane="best"/>
    <trip id="v565" type="car" depart="63678.41" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v566" type="car" depart="63681.49" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v567" type="car" depart="63688.58" from="E_K" to="S1_W" departLane="best"/>
    <vehicle id="v568" type="car" depart="63698.34" route="through_w" departLane="best"/>
    <trip id="v569" type="car" depart="63703.09" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v570" type="car" depart="63704.56" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v571" type="car" depart="63706.16" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v572" type="car" depart="63706.37" route="through_e" departLane="best"/>
    <trip id="v573" type="car" depart="63725.65" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v574" type="car" depart="63729.55" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v575" type="bus" depart="63733.63" from="KS_K" to="K_KNa" departLane="best"/>
    <vehicle id="v576" type="car" depart="63750.31" route="through_w" departLane="best"/>
    <trip id="v577" type="car" depart="63750.60" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v578" type="truck" depart="63751.33" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v579" type="car" depart="63759.17" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v580" type="car" depart="63760.11" route="through_e" departLane="best"/>
    <trip id="v581" type="car" depart="63761.35" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v582" type="car" depart="63761.83" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v583" type="car" depart="63766.78" from="KNa_K" to="K_E" departLane="best"/>
    <vehicle id="v584" type="car" depart="63772.63" route="through_w" departLane="best"/>
    <trip id="v585" type="car" depart="63777.30" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v586" type="car" depart="63779.45" from="N_J1" to="J2_S" departLane="best"/>
    <trip id="v587" type="car" depart="63779.78" from="KNb_K" to="S1_W" departLane="best"/>
    <vehicle id="v588" type="car" depart="63779.79" route="through_e" departLane="best"/>
    <trip id="v589" type="car" depart="63780.30" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v590" type="car" depart="63782.07" from="KNb_K" to="K_KNa" departLane="best"/>
    <trip id="v591" type="car" depart="63785.60" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v592" type="car" depart="63789.19" route="through_w" departLane="best"/>
    <trip id="v593" type="car" depart="63796.20" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v594" type="car" depart="63797.36" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v595" type="truck" depart="63800.56" from="KS_K" to="K_KNa" departLane="best"/>
    <vehicle id="v596" type="car" depart="63811.47" route="through_e" departLane="best"/>
    <trip id="v597" type="car" depart="63812.73" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v598" type="car" depart="63813.17" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v599" type="car" depart="63814.04" from="KS_K" to="J1_N" departLane="best"/>
    <vehicle id="v600" type="bus" depart="63824.45" route="through_w" departLane="best"/>
    <trip id="v601" type="car" depart="63826.19" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v602" type="car" depart="63826.76" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v603" type="car" depart="63830.54" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v604" type="car" depart="63830.91" route="through_e" departLane="best"/>
    <trip id="v605" type="car" depart="63835.22" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v606" type="car" depart="63835.49" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v607" type="car" depart="63838.39" from="N_J1" to="K_E" departLane="best"/>
    <vehicle id="v608" type="car" depart="63843.49" route="through_w" departLane="best"/>
    <trip id="v609" type="car" depart="63844.14" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v610" type="car" depart="63849.32" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v611" type="car" depart="63850.44" from="KNb_K" to="S1_W" departLane="best"/>
    <vehicle id="v612" type="truck" depart="63853.80" route="through_e" departLane="best"/>
    <trip id="v613" type="car" depart="63878.75" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v614" type="car" depart="63879.77" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v615" type="car" depart="63891.31" from="KS_K" to="J1_N" departLane="best"/>
    <vehicle id="v616" type="car" depart="63893.61" route="through_w" departLane="best"/>
    <trip id="v617" type="car" depart="63893.69" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v618" type="car" depart="63895.52" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v619" type="car" depart="63896.04" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v620" type="car" depart="63899.84" route="through_e" departLane="best"/>
    <trip id="v621" type="car" depart="63905.54" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v622" type="car" depart="63909.53" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v623" type="car" depart="63910.98" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v624" type="car" depart="63912.41" route="through_w" departLane="best"/>
    <trip id="v625" type="bus" depart="63918.43" from="N_J1" to="J2_S" departLane="best"/>
    <trip id="v626" type="car" depart="63921.38" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v627" type="car" depart="63923.28" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v628" type="car" depart="63926.50" route="through_e" departLane="best"/>
    <trip id="v629" type="truck" depart="63927.35" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v630" type="car" depart="63927.82" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v631" type="car" depart="63928.62" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v632" type="car" depart="63932.40" route="through_w" departLane="best"/>
    <trip id="v633" type="car" depart="63937.75" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v634" type="car" depart="63943.82" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v635" type="car" depart="63943.91" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v636" type="car" depart="63957.30" route="through_e" departLane="best"/>
    <trip id="v637" type="car" depart="63959.98" from="S_J2" to="K_KS" departLane="best"/>
    <trip id="v638" type="car" depart="63963.55" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v639" type="car" depart="63981.42" from="S_J2" to="K_KS" departLane="best"/>
    <vehicle id="v640" type="car" depart="63981.54" route="through_w" departLane="best"/>
    <trip id="v641" type="car" depart="63982.72" from="KS_K" to="K_KNb" departLane="best"/>
    <trip id="v642" type="car" depart="63983.75" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v643" type="car" depart="63984.80" from="S_J2" to="K_E" departLane="best"/>
    <vehicle id="v644" type="car" depart="63988.75" route="through_e" departLane="best"/>
    <trip id="v645" type="car" depart="63992.49" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v646" type="truck" depart="63993.71" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v647" type="car" depart="63999.16" from="S_J2" to="K_E" departLane="best"/>
    <vehicle id="v648" type="car" depart="64001.69" route="through_w" departLane="best"/>
    <trip id="v649" type="car" depart="64007.80" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v650" type="bus" depart="64012.29" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v651" type="car" depart="64012.70" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v652" type="car" depart="64015.49" route="through_e" departLane="best"/>
    <trip id="v653" type="car" depart="64028.83" from="KNa_K" to="J2_S" departLane="best"/>
    <trip id="v654" type="car" depart="64033.55" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v655" type="car" depart="64039.84" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v656" type="car" depart="64040.96" route="through_w" departLane="best"/>
    <trip id="v657" type="car" depart="64041.29" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v658" type="car" depart="64042.36" from="KNb_K" to="J1_N" departLane="best"/>
    <trip id="v659" type="car" depart="64042.80" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v660" type="car" depart="64044.06" route="through_e" departLane="best"/>
    <trip id="v661" type="car" depart="64063.32" from="KS_K" to="J1_N" departLane="best"/>
    <trip id="v662" type="car" depart="64064.05" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v663" type="truck" depart="64066.77" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v664" type="car" depart="64067.90" route="through_w" departLane="best"/>
    <trip id="v665" type="car" depart="64077.11" from="KS_K" to="J2_S" departLane="best"/>
    <trip id="v666" type="car" depart="64083.30" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v667" type="car" depart="64086.77" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v668" type="car" depart="64088.09" route="through_e" departLane="best"/>
    <trip id="v669" type="car" depart="64102.90" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v670" type="car" depart="64105.80" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v671" type="car" depart="64109.29" from="S_J2" to="K_KNb" departLane="best"/>
    <vehicle id="v672" type="car" depart="64114.27" route="through_w" departLane="best"/>
    <trip id="v673" type="car" depart="64114.96" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v674" type="car" depart="64124.41" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v675" type="bus" depart="64127.68" from="KS_K" to="J2_S" departLane="best"/>
    <vehicle id="v676" type="car" depart="64127.77" route="through_e" departLane="best"/>
    <trip id="v677" type="car" depart="64128.72" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v678" type="car" depart="64131.89" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v679" type="car" depart="64135.84" from="E_K" to="K_KNb" departLane="best"/>
    <vehicle id="v680" type="truck" depart="64137.07" route="through_w" departLane="best"/>
    <trip id="v681" type="car" depart="64142.60" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v682" type="car" depart="64145.24" from="N_J1" to="S1_W" departLane="best"/>
    <trip id="v683" type="car" depart="64153.11" from="KNa_K" to="J1_N" departLane="best"/>
    <vehicle id="v684" type="car" depart="64155.97" route="through_e" departLane="best"/>
    <trip id="v685" type="car" depart="64156.42" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v686" type="car" depart="64158.45" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v687" type="car" depart="64159.69" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v688" type="car" depart="64160.55" route="through_w" departLane="best"/>
    <trip id="v689" type="car" depart="64160.88" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v690" type="car" depart="64161.74" from="S_J2" to="J1_N" departLane="best"/>
    <trip id="v691" type="car" depart="64162.11" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v692" type="car" depart="64165.01" route="through_e" departLane="best"/>
    <trip id="v693" type="car" depart="64165.61" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v694" type="car" depart="64166.41" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v695" type="car" depart="64173.45" from="KNb_K" to="S1_W" departLane="best"/>
    <vehicle id="v696" type="car" depart="64187.29" route="through_w" departLane="best"/>
    <trip id="v697" type="truck" depart="64187.61" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v698" type="car" depart="64190.27" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v699" type="car" depart="64190.50" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v700" type="bus" depart="64197.52" route="through_e" departLane="best"/>
    <trip id="v701" type="car" depart="64197.78" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v702" type="car" depart="64205.96" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v703" type="car" depart="64213.00" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v704" type="car" depart="64213.37" route="through_w" departLane="best"/>
    <trip id="v705" type="car" depart="64213.91" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v706" type="car" depart="64228.23" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v707" type="car" depart="64228.74" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v708" type="car" depart="64234.85" route="through_e" departLane="best"/>
    <trip id="v709" type="car" depart="64237.62" from="KNa_K" to="K_KS" departLane="best"/>
    <trip id="v710" type="car" depart="64237.65" from="S_J2" to="K_E" departLane="best"/>
    <trip id="v711" type="car" depart="64238.80" from="N_J1" to="K_KS" departLane="best"/>
    <vehicle id="v712" type="car" depart="64242.52" route="through_w" departLane="best"/>
    <trip id="v713" type="car" depart="64245.45" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v714" type="truck" depart="64252.69" from="S_J2" to="J1_N" departLane="best"/>
    <trip id="v715" type="car" depart="64253.85" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v716" type="car" depart="64265.35" route="through_e" departLane="best"/>
    <trip id="v717" type="car" depart="64266.69" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v718" type="car" depart="64266.75" from="KNb_K" to="K_KNa" departLane="best"/>
    <trip id="v719" type="car" depart="64267.39" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v720" type="car" depart="64276.19" route="through_w" departLane="best"/>
    <trip id="v721" type="car" depart="64286.66" from="KNb_K" to="K_KS" departLane="best"/>
    <trip id="v722" type="car" depart="64290.37" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v723" type="car" depart="64290.40" from="KNb_K" to="J2_S" departLane="best"/>
    <vehicle id="v724" type="car" depart="64297.48" route="through_e" departLane="best"/>
    <trip id="v725" type="bus" depart="64298.53" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v726" type="car" depart="64304.19" from="KNa_K" to="K_E" departLane="best"/>
    <trip id="v727" type="car" depart="64306.62" from="KS_K" to="J1_N" departLane="best"/>
    <vehicle id="v728" type="car" depart="64307.23" route="through_w" departLane="best"/>
    <trip id="v729" type="car" depart="64307.44" from="KS_K" to="S1_W" departLane="best"/>
    <trip id="v730" type="car" depart="64309.10" from="KNb_K" to="K_E" departLane="best"/>
    <trip id="v731" type="truck" depart="64309.63" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v732" type="car" depart="64313.20" route="through_e" departLane="best"/>
    <trip id="v733" type="car" depart="64326.35" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v734" type="car" depart="64327.88" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v735" type="car" depart="64329.10" from="N_J1" to="S1_W" departLane="best"/>
    <vehicle id="v736" type="car" depart="64344.68" route="through_w" departLane="best"/>
    <trip id="v737" type="car" depart="64350.82" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v738" type="car" depart="64355.34" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v739" type="car" depart="64356.54" from="N_J1" to="K_KNa" departLane="best"/>
    <vehicle id="v740" type="car" depart="64356.96" route="through_e" departLane="best"/>
    <trip id="v741" type="car" depart="64359.10" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v742" type="car" depart="64368.35" from="KS_K" to="K_KNa" departLane="best"/>
    <trip id="v743" type="car" depart="64372.71" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v744" type="car" depart="64379.08" route="through_w" departLane="best"/>
    <trip id="v745" type="car" depart="64380.31" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v746" type="car" depart="64397.23" from="N_J1" to="K_KNb" departLane="best"/>
    <trip id="v747" type="car" depart="64398.56" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v748" type="truck" depart="64400.57" route="through_e" departLane="best"/>
    <trip id="v749" type="car" depart="64402.16" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v750" type="bus" depart="64403.51" from="KNa_K" to="S1_W" departLane="best"/>
    <trip id="v751" type="car" depart="64403.77" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v752" type="car" depart="64404.99" route="through_w" departLane="best"/>
    <trip id="v753" type="car" depart="64405.30" from="E_K" to="J2_S" departLane="best"/>
    <trip id="v754" type="car" depart="64421.02" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v755" type="car" depart="64423.30" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v756" type="car" depart="64423.50" route="through_e" departLane="best"/>
    <trip id="v757" type="car" depart="64423.71" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v758" type="car" depart="64428.48" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v759" type="car" depart="64431.71" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v760" type="car" depart="64435.77" route="through_w" departLane="best"/>
    <trip id="v761" type="car" depart="64439.80" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v762" type="car" depart="64443.99" from="S_J2" to="S1_W" departLane="best"/>
    <trip id="v763" type="car" depart="64467.00" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v764" type="car" depart="64472.66" route="through_e" departLane="best"/>
    <trip id="v765" type="truck" depart="64475.85" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v766" type="car" depart="64476.92" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v767" type="car" depart="64483.58" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v768" type="car" depart="64485.17" route="through_w" departLane="best"/>
    <trip id="v769" type="car" depart="64485.44" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v770" type="car" depart="64485.92" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v771" type="car" depart="64486.71" from="W_S1" to="K_KNa" departLane="best"/>
    <vehicle id="v772" type="car" depart="64489.29" route="through_e" departLane="best"/>
    <trip id="v773" type="car" depart="64489.82" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v774" type="car" depart="64494.43" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v775" type="bus" depart="64495.17" from="KNb_K" to="K_E" departLane="best"/>
    <vehicle id="v776" type="car" depart="64509.08" route="through_w" departLane="best"/>
    <trip id="v777" type="car" depart="64524.71" from="S_J2" to="K_KNa" departLane="best"/>
    <trip id="v778" type="car" depart="64525.48" from="KNb_K" to="J2_S" departLane="best"/>
    <trip id="v779" type="car" depart="64532.57" from="W_S1" to="J2_S" departLane="best"/>
    <vehicle id="v780" type="car" depart="64536.74" route="through_e" departLane="best"/>
    <trip id="v781" type="car" depart="64537.76" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v782" type="truck" depart="64538.73" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v783" type="car" depart="64539.21" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v784" type="car" depart="64544.78" route="through_w" departLane="best"/>
    <trip id="v785" type="car" depart="64546.24" from="N_J1" to="S1_W" departLane="best"/>
    <trip id="v786" type="car" depart="64547.67" from="N_J1" to="K_KNa" departLane="best"/>
    <trip id="v787" type="car" depart="64551.66" from="KNa_K" to="K_KNb" departLane="best"/>
    <vehicle id="v788" type="car" depart="64555.41" route="through_e" departLane="best"/>
    <trip id="v789" type="car" depart="64561.57" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v790" type="car" depart="64562.56" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v791" type="car" depart="64563.43" from="W_S1" to="J1_N" departLane="best"/>
    <vehicle id="v792" type="car" depart="64566.26" route="through_w" departLane="best"/>
    <trip id="v793" type="car" depart="64571.64" from="KNa_K" to="J1_N" departLane="best"/>
    <trip id="v794" type="car" depart="64576.46" from="N_J1" to="J2_S" departLane="best"/>
    <trip id="v795" type="car" depart="64576.89" from="KNb_K" to="K_KNa" departLane="best"/>
    <vehicle id="v796" type="car" depart="64586.66" route="through_e" departLane="best"/>
    <trip id="v797" type="car" depart="64590.14" from="E_K" to="K_KS" departLane="best"/>
    <trip id="v798" type="car" depart="64591.61" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v799" type="truck" depart="64592.50" from="KNa_K" to="J1_N" departLane="best"/>
    <vehicle id="v800" type="bus" depart="64597.24" route="through_w" departLane="best"/>
    <trip id="v801" type="car" depart="64597.69" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v802" type="car" depart="64602.09" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v803" type="car" depart="64616.20" from="KS_K" to="K_KNa" departLane="best"/>
    <vehicle id="v804" type="car" depart="64620.49" route="through_e" departLane="best"/>
    <trip id="v805" type="car" depart="64636.53" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v806" type="car" depart="64642.80" from="E_K" to="K_KNb" departLane="best"/>
    <trip id="v807" type="car" depart="64645.96" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v808" type="car" depart="64650.27" route="through_w" departLane="best"/>
    <trip id="v809" type="car" depart="64650.29" from="W_S1" to="K_KS" departLane="best"/>
    <trip id="v810" type="car" depart="64652.68" from="N_J1" to="K_E" departLane="best"/>
    <trip id="v811" type="car" depart="64658.39" from="KS_K" to="S1_W" departLane="best"/>
    <vehicle id="v812" type="car" depart="64664.14" route="through_e" departLane="best"/>
    <trip id="v813" type="car" depart="64664.72" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v814" type="car" depart="64666.87" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v815" type="car" depart="64677.82" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v816" type="truck" depart="64684.53" route="through_w" departLane="best"/>
    <trip id="v817" type="car" depart="64693.62" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v818" type="car" depart="64697.87" from="N_J1" to="K_KS" departLane="best"/>
    <trip id="v819" type="car" depart="64698.61" from="E_K" to="K_KNa" departLane="best"/>
    <vehicle id="v820" type="car" depart="64701.46" route="through_e" departLane="best"/>
    <trip id="v821" type="car" depart="64706.34" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v822" type="car" depart="64711.92" from="KNa_K" to="K_KNb" departLane="best"/>
    <trip id="v823" type="car" depart="64714.48" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v824" type="car" depart="64715.26" route="through_w" departLane="best"/>
    <trip id="v825" type="bus" depart="64721.69" from="E_K" to="K_KNa" departLane="best"/>
    <trip id="v826" type="car" depart="64721.76" from="KS_K" to="K_E" departLane="best"/>
    <trip id="v827" type="car" depart="64726.88" from="KS_K" to="J2_S" departLane="best"/>
    <vehicle id="v828" type="car" depart="64729.83" route="through_e" departLane="best"/>
    <trip id="v829" type="car" depart="64731.01" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v830" type="car" depart="64732.30" from="S_J2" to="K_E" departLane="best"/>
    <trip id="v831" type="car" depart="64734.58" from="E_K" to="J2_S" departLane="best"/>
    <vehicle id="v832" type="car" depart="64734.99" route="through_w" departLane="best"/>
    <trip id="v833" type="truck" depart="64737.95" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v834" type="car" depart="64740.00" from="W_S1" to="J2_S" departLane="best"/>
    <trip id="v835" type="car" depart="64748.77" from="E_K" to="K_KS" departLane="best"/>
    <vehicle id="v836" type="car" depart="64753.32" route="through_e" departLane="best"/>
    <trip id="v837" type="car" depart="64755.62" from="E_K" to="J1_N" departLane="best"/>
    <trip id="v838" type="car" depart="64759.30" from="W_S1" to="K_E" departLane="best"/>
    <trip id="v839" type="car" depart="64766.68" from="W_S1" to="K_KS" departLane="best"/>
    <vehicle id="v840" type="car" depart="64770.06" route="through_w" departLane="best"/>
    <trip id="v841" type="car" depart="64771.28" from="W_S1" to="J1_N" departLane="best"/>
    <trip id="v842" type="car" depart="64771.80" from="W_S1" to="K_KNb" departLane="best"/>
    <trip id="v843" type="car" depart="64778.50" from="W_S1" to="K_KNb" departLane="best"/>
    <vehicle id="v844" type="car" depart="64781.70" route="through_e" departLane="best"/>
    <trip id="v845" type="car" depart="64782.35" from="W_S1" to="K_KNa" departLane="best"/>
    <trip id="v846" type="car" depart="64783.08" from="E_K" to="S1_W" departLane="best"/>
    <trip id="v847" type="car" depart="64789.24" from="S_J2" to="S1_W" departLane="best"/>
    <vehicle id="v848" type="car" depart="64789.96" route="through_w" departLane="best"/>
    <trip id="v849" type="car" depart="64798.20" from="S_J2" to="K_KS" departLane="best"/>
</routes>
