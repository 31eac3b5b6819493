<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:22.604453+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="431.4"/>
    </spider_network>

    <output>
        <output-file value="16.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="16.67"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="26"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="actuated"/>
        <tls.layout value="opposites"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="349.01,410.29" convBoundary="0.00,0.00,780.41,820.57" origBoundary="-349.01,-410.29,431.40,410.29" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="350.09,418.78 348.93,416.42 347.39,415.26 345.47,415.30 343.15,416.52"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="15.26" length="15.22" shape="350.09,418.78 348.63,415.29 346.62,412.03 344.14,409.11 341.27,406.64"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="16.19" length="17.18" shape="350.09,418.78 349.22,414.79 348.93,410.29 349.22,405.79 350.09,401.80"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="7.56" length="2.98" shape="350.09,418.78 349.57,415.85"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="7.56" length="12.58" shape="349.57,415.85 349.31,414.36 350.28,411.21 352.98,409.32 357.41,408.69"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="5.93" length="9.09" shape="357.41,411.89 354.82,412.26 353.24,413.36 352.68,415.21 353.13,417.79"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="15.26" length="15.22" shape="357.41,411.89 353.65,412.20 349.92,413.11 346.38,414.56 343.15,416.52"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="16.19" length="17.18" shape="357.41,411.89 353.35,411.48 348.98,410.37 344.80,408.70 341.27,406.64"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="7.56" length="15.55" shape="357.41,411.89 352.98,411.26 350.28,409.37 349.31,406.22 350.09,401.80"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="5.93" length="9.09" shape="353.13,402.79 352.68,405.37 353.24,407.22 354.82,408.32 357.41,408.69"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="15.26" length="15.22" shape="353.13,402.79 352.26,406.47 351.97,410.29 352.26,414.11 353.13,417.79"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="16.19" length="17.18" shape="353.13,402.79 351.49,406.53 349.08,410.34 346.20,413.81 343.15,416.52"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.56" length="5.47" shape="353.13,402.79 351.16,406.81 350.37,407.41"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="7.56" length="10.08" shape="350.37,407.41 348.53,408.80 345.23,408.74 341.27,406.64"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.09" shape="343.15,404.06 345.47,405.28 347.39,405.32 348.93,404.16 350.09,401.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="15.26" length="15.22" shape="343.15,404.06 346.38,406.02 349.92,407.47 353.65,408.38 357.41,408.69"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="16.19" length="17.18" shape="343.15,404.06 346.20,406.77 349.08,410.24 351.49,414.05 353.13,417.79"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="7.56" length="5.47" shape="343.15,404.06 346.37,407.17 346.69,408.11"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="7.56" length="10.08" shape="346.69,408.11 347.44,410.29 346.37,413.41 343.15,416.52"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.09" shape="341.27,413.94 343.15,412.11 343.78,410.29 343.15,408.47 341.27,406.64"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="15.26" length="15.22" shape="341.27,413.94 344.14,411.47 346.62,408.55 348.63,405.29 350.09,401.80"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="16.19" length="17.18" shape="341.27,413.94 344.80,411.88 348.98,410.21 353.35,409.10 357.41,408.69"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.56" length="2.98" shape="341.27,413.94 343.90,412.54"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="7.56" length="12.58" shape="343.90,412.54 345.23,411.84 348.53,411.78 351.16,413.77 353.13,417.79"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.71" length="19.95" shape="775.66,401.03 778.18,405.66 779.02,410.29 778.18,414.92 775.66,419.55"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="7.38" length="8.16" shape="775.66,401.03 778.27,405.78 778.23,408.52"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="7.38" length="9.47" shape="778.23,408.52 778.22,409.18 775.51,411.21 770.13,411.89"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.57" length="9.38" shape="770.13,408.69 772.99,408.33 774.44,407.25 774.46,405.44 773.07,402.91"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="7.38" length="17.63" shape="770.13,408.69 775.51,409.37 778.22,411.40 778.27,414.80 775.66,419.55"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.57" length="9.38" shape="773.07,417.67 774.46,415.14 774.44,413.33 772.99,412.25 770.13,411.89"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.61" length="15.90" shape="773.07,417.67 775.08,413.98 775.75,410.29 775.08,406.60 773.07,402.91"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.71" length="19.95" shape="489.66,813.19 486.03,817.02 481.89,819.25 477.23,819.88 472.05,818.92"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="7.38" length="8.16" shape="489.66,813.19 485.95,817.15 483.33,817.95"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="7.38" length="9.47" shape="483.33,817.95 482.70,818.15 479.93,816.19 477.62,811.29"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.57" length="9.38" shape="480.66,810.30 481.89,812.91 483.37,813.95 485.09,813.42 487.07,811.31"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="7.38" length="17.63" shape="480.66,810.30 481.68,815.62 480.58,818.83 477.37,819.93 472.05,818.92"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.57" length="9.38" shape="473.04,815.87 475.87,816.41 477.58,815.83 478.16,814.12 477.62,811.29"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.61" length="15.90" shape="473.04,815.87 477.17,816.64 480.88,816.14 484.18,814.36 487.07,811.31"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.71" length="19.95" shape="9.28,668.56 4.52,666.30 1.12,663.05 -0.92,658.81 -1.60,653.58"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="7.38" length="8.16" shape="9.28,668.56 4.38,666.25 2.80,664.01"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="7.38" length="9.47" shape="2.80,664.01 2.42,663.48 3.42,660.23 7.38,656.52"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="5.57" length="9.38" shape="9.26,659.11 7.15,661.09 6.62,662.81 7.66,664.29 10.27,665.52"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="7.38" length="17.63" shape="9.26,659.11 4.51,661.72 1.11,661.67 -0.92,658.96 -1.60,653.58"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.57" length="9.38" shape="1.60,653.58 1.96,656.44 3.04,657.89 4.85,657.91 7.38,656.52"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.61" length="15.90" shape="1.60,653.58 2.14,657.74 3.77,661.12 6.48,663.71 10.27,665.52"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.71" length="19.95" shape="-1.60,167.00 -0.92,161.77 1.12,157.53 4.52,154.28 9.28,152.02"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="7.38" length="8.16" shape="-1.60,167.00 -0.92,161.62 0.72,159.43"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="7.38" length="9.47" shape="0.72,159.43 1.11,158.91 4.51,158.86 9.26,161.47"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.57" length="9.38" shape="7.38,164.06 4.85,162.67 3.04,162.69 1.96,164.14 1.60,167.00"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="7.38" length="17.63" shape="7.38,164.06 3.42,160.35 2.42,157.10 4.38,154.33 9.28,152.02"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.57" length="9.38" shape="10.27,155.06 7.66,156.29 6.62,157.77 7.15,159.49 9.26,161.47"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="9.61" length="15.90" shape="10.27,155.06 6.48,156.87 3.77,159.46 2.14,162.84 1.60,167.00"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="487.07,9.26 485.09,7.15 483.37,6.62 481.89,7.66 480.66,10.27"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="9.61" length="15.90" shape="487.07,9.26 484.18,6.21 480.88,4.43 477.17,3.93 473.04,4.70"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="10.71" length="19.95" shape="472.05,1.66 477.23,0.69 481.89,1.32 486.03,3.55 489.66,7.38"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="7.38" length="8.16" shape="472.05,1.66 477.37,0.64 479.96,1.52"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="7.38" length="9.47" shape="479.96,1.52 480.58,1.74 481.68,4.95 480.66,10.27"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="5.57" length="9.38" shape="477.62,9.28 478.16,6.45 477.58,4.74 475.87,4.16 473.04,4.70"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="7.38" length="17.63" shape="477.62,9.28 479.93,4.38 482.70,2.42 485.95,3.42 489.66,7.38"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="16.67" length="412.72" shape="357.41,408.69 770.13,408.69"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="412.71" shape="353.13,417.79 480.66,810.30"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="412.71" shape="343.15,416.52 9.26,659.11"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="16.67" length="412.71" shape="341.27,406.64 7.38,164.06"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="16.67" length="412.72" shape="350.09,401.80 477.62,9.28"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="412.72" shape="770.13,411.89 357.41,411.89"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="486.58" shape="775.66,419.55 489.66,813.19"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="16.67" length="486.58" shape="773.07,402.91 487.07,9.26"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="412.71" shape="477.62,811.29 350.09,418.78"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="486.58" shape="487.07,811.31 773.07,417.67"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="486.58" shape="472.05,818.92 9.28,668.56"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="412.71" shape="7.38,656.52 341.27,413.94"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="486.58" shape="10.27,665.52 473.04,815.87"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="16.67" length="486.58" shape="-1.60,653.58 -1.60,167.00"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="16.67" length="412.71" shape="9.26,161.47 343.15,404.06"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="16.67" length="486.58" shape="1.60,167.00 1.60,653.58"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="16.67" length="486.58" shape="9.28,152.02 472.05,1.66"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="16.67" length="412.72" shape="480.66,10.27 353.13,402.79"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="16.67" length="486.58" shape="489.66,7.38 775.66,401.03"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="16.67" length="486.58" shape="473.04,4.70 10.27,155.06"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="26" state="GGggrrrrrrrrggGgrrrr" minDur="7" maxDur="50"/>
        <phase duration="3"  state="yyyyrrrrrrrryyyyrrrr"/>
        <phase duration="26" state="rrrrrrrrggGgrrrrGGgg" minDur="7" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrrgyyyrrrryyyy"/>
        <phase duration="26" state="rrrrGGGGGrrrrrrrrrrr" minDur="7" maxDur="50"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="349.01" y="410.29" incLanes="B2A1_0 B1A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_20_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_21_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_22_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_23_0" shape="348.56,419.27 354.65,417.29 354.41,415.18 354.72,414.44 355.33,413.91 356.23,413.60 357.41,413.49 357.41,407.09 355.33,406.67 354.72,406.14 354.41,405.40 354.38,404.45 354.65,403.29 348.56,401.31 347.52,403.16 346.83,403.57 346.03,403.64 345.11,403.37 344.09,402.76 340.33,407.94 341.77,409.51 341.95,410.29 341.77,411.07 341.23,411.86 340.33,412.64 344.09,417.82 346.03,416.94 346.83,417.01 347.52,417.42 348.10,418.17">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="10000000100000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="10000100100000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="10000110000000000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="10000100000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="10001100010000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01001100100000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011110000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="01000010000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="01000110000011111000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00001110000001000111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="00111110000011000110" cont="1"/>
        <request index="12" response="00000000000000000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000100000000100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="10000000100000000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="10000000100000000011" foes="11100000110001100011" cont="1"/>
        <request index="16" response="00000000000001000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000001000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110010000001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000111110" foes="00001100011000111110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="780.41" y="410.29" incLanes="B5B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="776.96,400.09 771.78,403.85 772.64,405.65 772.54,406.28 772.09,406.73 771.29,407.00 770.13,407.09 770.13,413.49 772.09,413.85 772.54,414.30 772.64,414.93 772.39,415.74 771.78,416.73 776.96,420.49 779.01,417.09 780.25,413.69 780.66,410.29 780.25,406.89 779.01,403.49">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="482.32" y="820.57" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="490.95,814.13 485.77,810.37 484.33,811.75 483.70,811.85 483.13,811.56 482.63,810.88 482.19,809.80 476.10,811.78 476.36,813.76 476.08,814.33 475.51,814.61 474.66,814.62 473.53,814.35 471.55,820.44 475.42,821.34 479.04,821.47 482.40,820.81 485.50,819.37 488.35,817.14">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="663.86" incLanes="B2B3_0 A1B3_0 B4B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="8.79,670.08 10.77,663.99 9.01,663.05 8.72,662.48 8.82,661.85 9.31,661.16 10.20,660.41 6.44,655.23 4.64,656.09 4.01,655.99 3.56,655.54 3.29,654.74 3.20,653.58 -3.20,653.58 -2.87,657.54 -1.87,661.02 -0.20,664.01 2.13,666.52 5.13,668.54">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="0.00" y="156.72" incLanes="B3B4_0 A1B4_0 B5B4_0" intLanes=":B4_0_0 :B4_6_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0" shape="-3.20,167.00 3.20,167.00 3.56,165.04 4.01,164.59 4.64,164.49 5.45,164.74 6.44,165.35 10.20,160.17 8.82,158.73 8.72,158.10 9.01,157.53 9.69,157.03 10.77,156.59 8.79,150.50 5.13,152.04 2.13,154.06 -0.20,156.57 -1.87,159.56 -2.87,163.04">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="482.32" y="0.00" incLanes="B1B5_0 B4B5_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_6_0 :B5_4_0 :B5_5_0" shape="485.77,10.20 490.95,6.44 488.35,3.43 485.50,1.20 482.40,-0.24 479.04,-0.90 475.42,-0.77 471.55,0.13 473.53,6.22 475.51,5.96 476.08,6.24 476.36,6.81 476.37,7.66 476.10,8.79 482.19,10.77 483.13,9.01 483.70,8.72 484.33,8.82 485.02,9.31">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":A1_20_0" type="internal" x="349.57" y="415.85" incLanes=":A1_3_0 B4A1_0" intLanes=":A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_13_0 :A1_14_0 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_21_0" type="internal" x="350.37" y="407.41" incLanes=":A1_11_0 B3A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_6_0 :A1_7_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0"/>
    <junction id=":A1_22_0" type="internal" x="346.69" y="408.11" incLanes=":A1_15_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_6_0 :A1_10_0 :A1_11_0 :A1_17_0 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_23_0" type="internal" x="343.90" y="412.54" incLanes=":A1_19_0 B5A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_9_0 :A1_10_0 :A1_14_0 :A1_15_0"/>
    <junction id=":B1_6_0" type="internal" x="778.23" y="408.52" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="483.33" y="817.95" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="2.80" y="664.01" incLanes=":B3_1_0 B4B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>
    <junction id=":B4_6_0" type="internal" x="0.72" y="159.43" incLanes=":B4_1_0 B5B4_0" intLanes=":B4_3_0 :B4_4_0 :B4_5_0"/>
    <junction id=":B5_6_0" type="internal" x="479.96" y="1.52" incLanes=":B5_3_0 B1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_5_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B5" fromLane="0" toLane="0" via=":B4_3_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="r" state="m"/>
    <connection from="A1B5" to="B5B1" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="O"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_5_0" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="R" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="R" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="O"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="R" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_2_0" dir="L" state="M"/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="R" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B5B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" via=":A1_20_0" dir="l" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" via=":A1_22_0" dir="l" state="m"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_1" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_1" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_4" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_2" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_3" to="B5A1" fromLane="0" toLane="0" via=":B5_6_0" dir="l" state="m"/>
    <connection from=":B5_6" to="B5A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
