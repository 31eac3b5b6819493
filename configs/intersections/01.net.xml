<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:18.516705+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="449.2"/>
    </spider_network>

    <output>
        <output-file value="01.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="16.67"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="33"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
        <tls.layout value="incoming"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="363.41,427.21" convBoundary="0.00,0.00,812.61,854.43" origBoundary="-363.41,-427.21,449.20,427.21" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="364.49,435.70 363.33,433.34 361.79,432.18 359.87,432.22 357.55,433.44"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="15.26" length="15.22" shape="364.49,435.70 363.03,432.21 361.02,428.95 358.54,426.03 355.67,423.56"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="16.19" length="17.18" shape="364.49,435.70 363.62,431.71 363.33,427.21 363.62,422.71 364.49,418.72"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="7.56" length="15.55" shape="364.49,435.70 363.71,431.28 364.68,428.13 367.38,426.24 371.81,425.61"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="5.93" length="9.09" shape="371.81,428.81 369.22,429.18 367.64,430.28 367.08,432.13 367.53,434.71"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="15.26" length="15.22" shape="371.81,428.81 368.05,429.12 364.32,430.03 360.78,431.48 357.55,433.44"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="16.19" length="17.18" shape="371.81,428.81 367.75,428.40 363.38,427.29 359.20,425.62 355.67,423.56"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="7.56" length="15.55" shape="371.81,428.81 367.38,428.18 364.68,426.29 363.71,423.14 364.49,418.72"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="5.93" length="9.09" shape="367.53,419.71 367.08,422.29 367.64,424.14 369.22,425.24 371.81,425.61"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="15.26" length="15.22" shape="367.53,419.71 366.66,423.39 366.37,427.21 366.66,431.03 367.53,434.71"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="16.19" length="17.18" shape="367.53,419.71 365.89,423.45 363.48,427.26 360.60,430.73 357.55,433.44"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.56" length="15.55" shape="367.53,419.71 365.56,423.73 362.93,425.72 359.63,425.66 355.67,423.56"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.09" shape="357.55,420.98 359.87,422.20 361.79,422.24 363.33,421.08 364.49,418.72"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="15.26" length="15.22" shape="357.55,420.98 360.78,422.94 364.32,424.39 368.05,425.30 371.81,425.61"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="16.19" length="17.18" shape="357.55,420.98 360.60,423.69 363.48,427.16 365.89,430.97 367.53,434.71"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="7.56" length="15.55" shape="357.55,420.98 360.77,424.09 361.84,427.21 360.77,430.33 357.55,433.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.09" shape="355.67,430.86 357.55,429.03 358.18,427.21 357.55,425.39 355.67,423.56"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="15.26" length="15.22" shape="355.67,430.86 358.54,428.39 361.02,425.47 363.03,422.21 364.49,418.72"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="16.19" length="17.18" shape="355.67,430.86 359.20,428.80 363.38,427.13 367.75,426.02 371.81,425.61"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.56" length="15.55" shape="355.67,430.86 359.63,428.76 362.93,428.70 365.56,430.69 367.53,434.71"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.71" length="19.95" shape="807.86,417.95 810.38,422.58 811.22,427.21 810.38,431.84 807.86,436.47"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="7.38" length="8.16" shape="807.86,417.95 810.47,422.70 810.43,425.44"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="7.38" length="9.47" shape="810.43,425.44 810.42,426.10 807.71,428.13 802.33,428.81"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.57" length="9.38" shape="802.33,425.61 805.19,425.25 806.64,424.17 806.66,422.36 805.27,419.83"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="7.38" length="17.63" shape="802.33,425.61 807.71,426.29 810.42,428.32 810.47,431.72 807.86,436.47"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.57" length="9.38" shape="805.27,434.59 806.66,432.06 806.64,430.25 805.19,429.17 802.33,428.81"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.61" length="15.90" shape="805.27,434.59 807.28,430.90 807.95,427.21 807.28,423.52 805.27,419.83"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.71" length="19.95" shape="509.56,847.05 505.93,850.88 501.79,853.11 497.13,853.74 491.95,852.77"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="7.38" length="8.16" shape="509.56,847.05 505.85,851.01 503.23,851.81"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="7.38" length="9.47" shape="503.23,851.81 502.60,852.01 499.83,850.05 497.52,845.15"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.57" length="9.38" shape="500.56,844.16 501.79,846.77 503.27,847.81 504.99,847.28 506.97,845.17"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="7.38" length="17.63" shape="500.56,844.16 501.58,849.48 500.48,852.69 497.27,853.79 491.95,852.77"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.57" length="9.38" shape="492.94,849.73 495.77,850.27 497.48,849.69 498.06,847.98 497.52,845.15"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.61" length="15.90" shape="492.94,849.73 497.07,850.50 500.78,850.00 504.08,848.22 506.97,845.17"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.71" length="19.95" shape="9.28,695.95 4.52,693.69 1.12,690.44 -0.92,686.20 -1.60,680.97"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="7.38" length="8.16" shape="9.28,695.95 4.38,693.64 2.80,691.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="7.38" length="9.47" shape="2.80,691.40 2.42,690.87 3.42,687.62 7.38,683.91"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="5.57" length="9.38" shape="9.26,686.50 7.15,688.48 6.62,690.20 7.66,691.68 10.27,692.91"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="7.38" length="17.63" shape="9.26,686.50 4.51,689.11 1.11,689.06 -0.92,686.35 -1.60,680.97"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.57" length="9.38" shape="1.60,680.97 1.96,683.83 3.04,685.28 4.85,685.30 7.38,683.91"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.61" length="15.90" shape="1.60,680.97 2.14,685.13 3.77,688.51 6.48,691.10 10.27,692.91"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.71" length="19.95" shape="-1.60,173.46 -0.92,168.23 1.12,163.99 4.52,160.74 9.28,158.48"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="7.38" length="8.16" shape="-1.60,173.46 -0.92,168.08 0.72,165.89"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="7.38" length="9.47" shape="0.72,165.89 1.11,165.37 4.51,165.32 9.26,167.93"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.57" length="9.38" shape="7.38,170.52 4.85,169.13 3.04,169.15 1.96,170.60 1.60,173.46"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="7.38" length="17.63" shape="7.38,170.52 3.42,166.81 2.42,163.56 4.38,160.79 9.28,158.48"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.57" length="9.38" shape="10.27,161.52 7.66,162.75 6.62,164.23 7.15,165.95 9.26,167.93"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="9.61" length="15.90" shape="10.27,161.52 6.48,163.33 3.77,165.92 2.14,169.30 1.60,173.46"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="506.97,9.26 504.99,7.15 503.27,6.62 501.79,7.66 500.56,10.27"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="9.61" length="15.90" shape="506.97,9.26 504.08,6.21 500.78,4.43 497.07,3.93 492.94,4.70"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="10.71" length="19.95" shape="491.95,1.66 497.13,0.69 501.79,1.32 505.93,3.55 509.56,7.38"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="7.38" length="8.16" shape="491.95,1.66 497.27,0.64 499.86,1.52"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="7.38" length="9.47" shape="499.86,1.52 500.48,1.74 501.58,4.95 500.56,10.27"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="5.57" length="9.38" shape="497.52,9.28 498.06,6.45 497.48,4.74 495.77,4.16 492.94,4.70"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="7.38" length="17.63" shape="497.52,9.28 499.83,4.38 502.60,2.42 505.85,3.42 509.56,7.38"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="16.67" length="430.52" shape="371.81,425.61 802.33,425.61"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="430.52" shape="367.53,434.71 500.56,844.16"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="430.52" shape="357.55,433.44 9.26,686.50"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="16.67" length="430.51" shape="355.67,423.56 7.38,170.52"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="16.67" length="430.51" shape="364.49,418.72 497.52,9.28"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="430.52" shape="802.33,428.81 371.81,428.81"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="507.51" shape="807.86,436.47 509.56,847.05"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="16.67" length="507.50" shape="805.27,419.83 506.97,9.26"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="430.52" shape="497.52,845.15 364.49,435.70"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="507.51" shape="506.97,845.17 805.27,434.59"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="507.50" shape="491.95,852.77 9.28,695.95"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="430.52" shape="7.38,683.91 355.67,430.86"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="507.50" shape="10.27,692.91 492.94,849.73"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="16.67" length="507.51" shape="-1.60,680.97 -1.60,173.46"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="16.67" length="430.51" shape="9.26,167.93 357.55,420.98"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="16.67" length="507.51" shape="1.60,173.46 1.60,680.97"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="16.67" length="507.50" shape="9.28,158.48 491.95,1.66"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="16.67" length="430.51" shape="500.56,10.27 367.53,419.71"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="16.67" length="507.50" shape="509.56,7.38 807.86,417.95"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="16.67" length="507.50" shape="492.94,4.70 10.27,161.52"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGGrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrrr"/>
        <phase duration="33" state="rrrrGGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrrr"/>
        <phase duration="33" state="rrrrrrrrGGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrrrrrr"/>
        <phase duration="33" state="rrrrrrrrrrrrGGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyyrrrr"/>
        <phase duration="33" state="rrrrrrrrrrrrrrrrGGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="363.41" y="427.21" incLanes="B2A1_0 B1A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0" shape="362.96,436.19 369.05,434.21 368.81,432.10 369.12,431.36 369.73,430.83 370.63,430.52 371.81,430.41 371.81,424.01 369.73,423.59 369.12,423.06 368.81,422.32 368.78,421.37 369.05,420.21 362.96,418.23 361.92,420.08 361.23,420.49 360.43,420.56 359.51,420.29 358.49,419.68 354.73,424.86 356.17,426.43 356.35,427.21 356.17,427.99 355.63,428.78 354.73,429.56 358.49,434.74 360.43,433.86 361.23,433.93 361.92,434.34 362.50,435.09">
        <request index="0"  response="00000000010000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000110001000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100100110000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110001101000000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="10000100001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="10000100011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000111000000100" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011111000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="01000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="01000000000000000000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00110000000000000000" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00100000000000000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01100000111100000100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11100000111001000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="11100000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000000010000000000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00000000011000000000" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="812.61" y="427.21" incLanes="B5B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="809.16,417.01 803.98,420.77 804.84,422.57 804.74,423.20 804.29,423.65 803.49,423.92 802.33,424.01 802.33,430.41 804.29,430.77 804.74,431.22 804.84,431.85 804.59,432.66 803.98,433.65 809.16,437.41 811.21,434.01 812.45,430.61 812.86,427.21 812.45,423.81 811.21,420.41">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="502.22" y="854.43" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="510.85,847.99 505.67,844.23 504.23,845.61 503.60,845.71 503.03,845.42 502.53,844.74 502.09,843.66 496.00,845.64 496.26,847.62 495.98,848.19 495.41,848.47 494.56,848.48 493.43,848.21 491.45,854.30 495.32,855.20 498.94,855.33 502.30,854.67 505.40,853.23 508.25,851.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="691.25" incLanes="B2B3_0 A1B3_0 B4B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="8.79,697.47 10.77,691.38 9.01,690.44 8.72,689.87 8.82,689.24 9.31,688.55 10.20,687.80 6.44,682.62 4.64,683.48 4.01,683.38 3.56,682.93 3.29,682.13 3.20,680.97 -3.20,680.97 -2.87,684.93 -1.87,688.41 -0.20,691.40 2.13,693.91 5.13,695.93">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="0.00" y="163.18" incLanes="B3B4_0 A1B4_0 B5B4_0" intLanes=":B4_0_0 :B4_6_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0" shape="-3.20,173.46 3.20,173.46 3.56,171.50 4.01,171.05 4.64,170.95 5.45,171.20 6.44,171.81 10.20,166.63 8.82,165.19 8.72,164.56 9.01,163.99 9.69,163.49 10.77,163.05 8.79,156.96 5.13,158.50 2.13,160.52 -0.20,163.03 -1.87,166.02 -2.87,169.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="502.22" y="0.00" incLanes="B1B5_0 B4B5_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_6_0 :B5_4_0 :B5_5_0" shape="505.67,10.20 510.85,6.44 508.25,3.43 505.40,1.20 502.30,-0.24 498.94,-0.90 495.32,-0.77 491.45,0.13 493.43,6.22 495.41,5.96 495.98,6.24 496.26,6.81 496.27,7.66 496.00,8.79 502.09,10.77 503.03,9.01 503.60,8.72 504.23,8.82 504.92,9.31">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":B1_6_0" type="internal" x="810.43" y="425.44" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="503.23" y="851.81" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="2.80" y="691.40" incLanes=":B3_1_0 B4B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>
    <junction id=":B4_6_0" type="internal" x="0.72" y="165.89" incLanes=":B4_1_0 B5B4_0" intLanes=":B4_3_0 :B4_4_0 :B4_5_0"/>
    <junction id=":B5_6_0" type="internal" x="499.86" y="1.52" incLanes=":B5_3_0 B1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_5_0"/>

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
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_5_0" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="r" state="O"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="R" state="O"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="R" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="R" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_2_0" dir="L" state="M"/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="R" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B5B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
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
