<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:18.155860+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="230.9"/>
    </spider_network>

    <output>
        <output-file value="00.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="36"/>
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

    <location netOffset="186.80,219.60" convBoundary="0.00,0.00,417.70,439.20" origBoundary="-186.80,-219.60,230.90,219.60" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="186.19,233.27 185.04,230.91 183.50,229.75 181.57,229.79 179.26,231.01"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="11.11" length="21.96" shape="186.19,233.27 184.06,227.37 181.78,223.25 178.56,219.80 173.62,215.95"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="11.11" length="26.83" shape="186.19,233.27 184.45,226.32 183.88,219.60 184.45,212.88 186.19,205.93"/>
        <lane id=":A1_2_1" index="1" speed="11.11" length="26.83" shape="189.24,232.28 187.50,225.64 186.92,219.60 187.50,213.56 189.24,206.92"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="8.89" length="6.34" shape="189.24,232.28 188.15,226.03"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="8.89" length="15.67" shape="188.15,226.03 189.51,221.57 193.33,218.89 199.61,218.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="5.93" length="9.10" shape="199.61,224.40 197.02,224.77 195.44,225.87 194.87,227.72 195.32,230.30"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="11.11" length="21.96" shape="199.61,224.40 193.35,224.61 188.72,225.50 184.45,227.50 179.26,231.01"/>
        <lane id=":A1_6_1" index="1" speed="11.11" length="23.91" shape="199.61,221.20 193.05,221.50 187.78,222.61 182.86,224.82 177.38,228.42"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="11.11" length="26.44" shape="199.61,221.20 192.47,221.21 185.90,220.78 179.68,219.25 173.62,215.95"/>
        <lane id=":A1_8_1" index="1" speed="11.11" length="26.44" shape="199.61,221.20 192.76,220.80 186.84,219.49 181.27,217.07 175.50,213.37"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="8.89" length="6.34" shape="199.61,221.20 193.33,220.31"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="8.89" length="15.67" shape="193.33,220.31 189.51,217.63 188.15,213.17 189.24,206.92"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="5.93" length="9.10" shape="195.32,208.90 194.87,211.48 195.44,213.33 197.02,214.43 199.61,214.80"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="11.11" length="21.96" shape="195.32,208.90 193.58,214.92 193.01,219.60 193.58,224.28 195.32,230.30"/>
        <lane id=":A1_12_1" index="1" speed="11.11" length="23.91" shape="192.28,207.91 190.54,214.24 189.96,219.60 190.54,224.96 192.28,231.29"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="11.11" length="26.44" shape="192.28,207.91 190.08,214.71 187.64,220.82 184.27,226.26 179.26,231.01"/>
        <lane id=":A1_14_1" index="1" speed="11.11" length="26.44" shape="192.28,207.91 189.79,214.30 186.70,219.53 182.68,224.08 177.38,228.42"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="8.89" length="3.60" shape="192.28,207.91 190.70,211.15"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="8.89" length="18.41" shape="190.70,211.15 189.49,213.61 185.76,216.41 181.10,216.33 175.50,213.37"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="5.93" length="9.09" shape="179.26,208.19 181.57,209.41 183.50,209.45 185.04,208.29 186.19,205.93"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="11.11" length="21.96" shape="179.26,208.19 184.45,211.70 188.72,213.70 193.35,214.59 199.61,214.80"/>
        <lane id=":A1_18_1" index="1" speed="11.11" length="23.91" shape="177.38,210.78 182.86,214.38 187.78,216.59 193.05,217.70 199.61,218.00"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="11.11" length="26.44" shape="177.38,210.78 183.16,214.97 188.23,219.18 192.35,224.06 195.32,230.30"/>
        <lane id=":A1_20_1" index="1" speed="11.11" length="26.44" shape="177.38,210.78 182.68,215.12 186.70,219.67 189.79,224.90 192.28,231.29"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="8.89" length="3.60" shape="177.38,210.78 179.96,213.28"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" speed="8.89" length="18.41" shape="179.96,213.28 181.93,215.19 183.45,219.60 181.93,224.01 177.38,228.42"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="5.93" length="9.10" shape="173.62,223.25 175.50,221.42 176.12,219.60 175.50,217.78 173.62,215.95"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="11.11" length="21.96" shape="173.62,223.25 178.56,219.40 181.78,215.95 184.06,211.83 186.19,205.93"/>
        <lane id=":A1_24_1" index="1" speed="11.11" length="23.91" shape="175.50,225.83 180.62,221.74 184.24,217.74 186.92,213.06 189.24,206.92"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="11.11" length="26.44" shape="175.50,225.83 181.27,221.63 186.84,218.11 192.76,215.70 199.61,214.80"/>
        <lane id=":A1_26_1" index="1" speed="11.11" length="26.44" shape="175.50,225.83 181.27,222.13 186.84,219.71 192.76,218.40 199.61,218.00"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="8.89" length="22.01" shape="175.50,225.83 181.10,222.87 185.76,222.79 189.49,225.59 192.28,231.29"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="11.11" length="34.96" shape="411.85,203.38 416.27,211.49 417.74,219.60 416.27,227.71 411.85,235.82"/>
        <lane id=":B1_0_1" index="1" speed="11.11" length="30.90" shape="409.26,205.26 413.17,212.43 414.47,219.60 413.17,226.77 409.26,233.94"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.82" length="11.10" shape="409.26,205.26 413.10,212.23 413.05,215.38"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.82" length="14.78" shape="413.05,215.38 413.02,217.22 409.03,220.20 401.14,221.20"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.57" length="9.38" shape="401.14,214.80 404.00,214.44 405.45,213.36 405.47,211.55 404.08,209.02"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.82" length="25.88" shape="401.14,218.00 409.03,219.00 413.02,221.98 413.10,226.97 409.26,233.94"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.57" length="9.38" shape="404.08,230.18 405.47,227.65 405.45,225.84 404.00,224.76 401.14,224.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="11.11" length="22.79" shape="404.08,230.18 406.96,224.89 407.92,219.60 406.96,214.31 404.08,209.02"/>
        <lane id=":B1_6_1" index="1" speed="11.11" length="26.85" shape="406.67,232.06 410.07,225.83 411.20,219.60 410.07,213.37 406.67,207.14"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="11.11" length="34.96" shape="271.77,428.62 265.42,435.33 258.16,439.24 249.99,440.34 240.92,438.65"/>
        <lane id=":B2_0_1" index="1" speed="11.11" length="30.90" shape="269.18,426.74 263.57,432.67 257.15,436.13 249.93,437.10 241.91,435.60"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.82" length="11.10" shape="269.18,426.74 263.73,432.54 260.73,433.47"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.82" length="14.78" shape="260.73,433.47 258.97,434.01 254.90,431.15 251.51,423.94"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.57" length="9.38" shape="257.60,421.97 258.83,424.58 260.30,425.62 262.03,425.08 264.00,422.98"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.82" length="25.88" shape="254.55,422.96 256.05,430.77 254.44,435.49 249.72,437.10 241.91,435.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.57" length="9.38" shape="243.88,429.52 246.72,430.06 248.42,429.47 249.01,427.77 248.47,424.93"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="11.11" length="22.79" shape="243.88,429.52 249.80,430.62 255.13,429.90 259.86,427.36 264.00,422.98"/>
        <lane id=":B2_6_1" index="1" speed="11.11" length="26.85" shape="242.89,432.56 249.87,433.86 256.14,433.02 261.71,430.01 266.59,424.86"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="11.11" length="34.96" shape="14.27,365.00 5.92,361.04 -0.03,355.34 -3.61,347.92 -4.80,338.76"/>
        <lane id=":B3_0_1" index="1" speed="11.11" length="30.90" shape="15.26,361.96 7.88,358.46 2.61,353.42 -0.55,346.86 -1.60,338.76"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.82" length="11.10" shape="15.26,361.96 8.05,358.57 6.24,356.00"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.82" length="14.78" shape="6.24,356.00 5.19,354.50 6.66,349.74 12.46,344.29"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" shape="16.22,349.47 14.12,351.44 13.58,353.17 14.62,354.64 17.23,355.87"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.82" length="25.88" shape="14.34,346.88 7.37,350.72 2.38,350.64 -0.60,346.65 -1.60,338.76"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.57" length="9.38" shape="4.80,338.76 5.16,341.62 6.24,343.07 8.05,343.09 10.58,341.70"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="11.11" length="22.79" shape="4.80,338.76 5.58,344.73 7.91,349.57 11.79,353.29 17.23,355.87"/>
        <lane id=":B3_6_1" index="1" speed="11.11" length="26.85" shape="1.60,338.76 2.52,345.79 5.26,351.50 9.84,355.87 16.24,358.92"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="11.11" length="34.96" shape="-4.80,100.44 -3.61,91.28 -0.03,83.86 5.92,78.16 14.27,74.20"/>
        <lane id=":B4_0_1" index="1" speed="11.11" length="30.90" shape="-1.60,100.44 -0.55,92.34 2.61,85.78 7.88,80.74 15.26,77.24"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.82" length="11.10" shape="-1.60,100.44 -0.60,92.55 1.28,90.03"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.82" length="14.78" shape="1.28,90.03 2.38,88.56 7.37,88.48 14.34,92.32"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" shape="10.58,97.50 8.05,96.11 6.24,96.13 5.16,97.58 4.80,100.44"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="8.82" length="25.88" shape="12.46,94.91 6.66,89.46 5.19,84.70 8.05,80.63 15.26,77.24"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="5.57" length="9.38" shape="17.23,83.33 14.62,84.56 13.58,86.03 14.12,87.76 16.22,89.73"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="11.11" length="22.79" shape="17.23,83.33 11.79,85.91 7.91,89.63 5.58,94.47 4.80,100.44"/>
        <lane id=":B4_6_1" index="1" speed="11.11" length="26.85" shape="16.24,80.28 9.84,83.33 5.26,87.70 2.52,93.41 1.60,100.44"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="264.00,16.22 262.03,14.12 260.30,13.58 258.83,14.62 257.60,17.23"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="11.11" length="22.79" shape="264.00,16.22 259.86,11.84 255.13,9.30 249.80,8.58 243.88,9.68"/>
        <lane id=":B5_1_1" index="1" speed="11.11" length="26.85" shape="266.59,14.34 261.71,9.19 256.14,6.18 249.87,5.34 242.89,6.64"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="11.11" length="34.96" shape="240.92,0.55 249.99,-1.14 258.16,-0.04 265.42,3.87 271.77,10.58"/>
        <lane id=":B5_3_1" index="1" speed="11.11" length="30.90" shape="241.91,3.60 249.93,2.10 257.15,3.07 263.57,6.53 269.18,12.46"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="8.82" length="11.10" shape="241.91,3.60 249.72,2.10 252.70,3.12"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="8.82" length="14.78" shape="252.70,3.12 254.44,3.71 256.05,8.43 254.55,16.24"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="5.57" length="9.38" shape="248.47,14.27 249.01,11.43 248.42,9.73 246.72,9.14 243.88,9.68"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="8.82" length="25.88" shape="251.51,15.26 254.90,8.05 258.97,5.19 263.73,6.66 269.18,12.46"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="201.53" shape="199.61,214.80 401.14,214.80"/>
        <lane id="A1B1_1" index="1" speed="11.11" length="201.53" shape="199.61,218.00 401.14,218.00"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="201.53" shape="195.32,230.30 257.60,421.97"/>
        <lane id="A1B2_1" index="1" speed="11.11" length="201.53" shape="192.28,231.29 254.55,422.96"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="201.53" shape="179.26,231.01 16.22,349.47"/>
        <lane id="A1B3_1" index="1" speed="11.11" length="201.53" shape="177.38,228.42 14.34,346.88"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="11.11" length="201.53" shape="173.62,215.95 10.58,97.50"/>
        <lane id="A1B4_1" index="1" speed="11.11" length="201.53" shape="175.50,213.37 12.46,94.91"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="11.11" length="201.53" shape="186.19,205.93 248.47,14.27"/>
        <lane id="A1B5_1" index="1" speed="11.11" length="201.53" shape="189.24,206.92 251.51,15.26"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="201.53" shape="401.14,224.40 199.61,224.40"/>
        <lane id="B1A1_1" index="1" speed="11.11" length="201.53" shape="401.14,221.20 199.61,221.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="238.32" shape="411.85,235.82 271.77,428.62"/>
        <lane id="B1B2_1" index="1" speed="11.11" length="238.32" shape="409.26,233.94 269.18,426.74"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="11.11" length="238.32" shape="404.08,209.02 264.00,16.22"/>
        <lane id="B1B5_1" index="1" speed="11.11" length="238.32" shape="406.67,207.14 266.59,14.34"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="201.53" shape="248.47,424.93 186.19,233.27"/>
        <lane id="B2A1_1" index="1" speed="11.11" length="201.53" shape="251.51,423.94 189.24,232.28"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="238.32" shape="264.00,422.98 404.08,230.18"/>
        <lane id="B2B1_1" index="1" speed="11.11" length="238.32" shape="266.59,424.86 406.67,232.06"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="238.31" shape="240.92,438.65 14.27,365.00"/>
        <lane id="B2B3_1" index="1" speed="11.11" length="238.31" shape="241.91,435.60 15.26,361.96"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="201.53" shape="10.58,341.70 173.62,223.25"/>
        <lane id="B3A1_1" index="1" speed="11.11" length="201.53" shape="12.46,344.29 175.50,225.83"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="238.31" shape="17.23,355.87 243.88,429.52"/>
        <lane id="B3B2_1" index="1" speed="11.11" length="238.31" shape="16.24,358.92 242.89,432.56"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="11.11" length="238.32" shape="-4.80,338.76 -4.80,100.44"/>
        <lane id="B3B4_1" index="1" speed="11.11" length="238.32" shape="-1.60,338.76 -1.60,100.44"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="11.11" length="201.53" shape="16.22,89.73 179.26,208.19"/>
        <lane id="B4A1_1" index="1" speed="11.11" length="201.53" shape="14.34,92.32 177.38,210.78"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="11.11" length="238.32" shape="4.80,100.44 4.80,338.76"/>
        <lane id="B4B3_1" index="1" speed="11.11" length="238.32" shape="1.60,100.44 1.60,338.76"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="11.11" length="238.31" shape="14.27,74.20 240.92,0.55"/>
        <lane id="B4B5_1" index="1" speed="11.11" length="238.31" shape="15.26,77.24 241.91,3.60"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="11.11" length="201.53" shape="257.60,17.23 195.32,208.90"/>
        <lane id="B5A1_1" index="1" speed="11.11" length="201.53" shape="254.55,16.24 192.28,207.91"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="11.11" length="238.32" shape="271.77,10.58 411.85,203.38"/>
        <lane id="B5B1_1" index="1" speed="11.11" length="238.32" shape="269.18,12.46 409.26,205.26"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="11.11" length="238.31" shape="243.88,9.68 17.23,83.33"/>
        <lane id="B5B4_1" index="1" speed="11.11" length="238.31" shape="242.89,6.64 16.24,80.28"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="36" state="ggGGgrrrrrrGGGgggrrrrrrrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="ggyygrrrrrryyygggrrrrrrrrrrrr"/>
        <phase duration="6"  state="ggrrGrrrrrrrrrGGgrrrrrrrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrryrrrrrrrrryyyrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrrgggGGgrrrrrrGGGgggrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrgggyygrrrrrryyygggrrrrrr"/>
        <phase duration="6"  state="rrrrrgggrrGrrrrrrrrrGGgrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrryyyrryrrrrrrrrryyyrrrrrr"/>
        <phase duration="36" state="GrrrrrrrrrrrrrrrrrrrrrrGGGGGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yrrrrrrrrrrrrrrrrrrrrrryyyyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="186.80" y="219.60" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_29_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_30_0 :A1_11_0 :A1_12_0 :A1_12_1 :A1_14_0 :A1_14_1 :A1_31_0 :A1_17_0 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_32_0 :A1_23_0 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1 :A1_28_0" shape="184.67,233.76 196.84,229.80 196.60,227.69 196.92,226.95 197.52,226.42 198.42,226.11 199.61,226.00 199.61,213.20 197.52,212.78 196.92,212.25 196.60,211.51 196.58,210.56 196.84,209.40 184.67,205.44 183.63,207.29 182.94,207.71 182.13,207.78 181.22,207.51 180.20,206.89 172.68,217.25 174.11,218.82 174.29,219.60 174.11,220.38 173.57,221.17 172.68,221.95 180.20,232.31 182.13,231.42 182.94,231.49 183.63,231.91 184.20,232.66">
        <request index="0"  response="00000000000001100000000000000" foes="00000000000001100000011000000" cont="0"/>
        <request index="1"  response="00000010000001100000000000000" foes="11111110000001100001111000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000" foes="11111001111111100011111000000" cont="0"/>
        <request index="3"  response="00000000000000000010000000000" foes="11111001111111100011111000000" cont="0"/>
        <request index="4"  response="00000000000000011010000000000" foes="11100001111000011011111000000" cont="1"/>
        <request index="5"  response="00000001100000011000000000000" foes="00000001100000011000000000000" cont="0"/>
        <request index="6"  response="00000001100001111000000011111" foes="10000011100001111000000011111" cont="0"/>
        <request index="7"  response="00000001100001111000000011111" foes="10000011100001111000000011111" cont="0"/>
        <request index="8"  response="01100000000011111000000011110" foes="01111111100011111000000011110" cont="0"/>
        <request index="9"  response="01100000000011111000000011110" foes="01111111100011111000000011110" cont="0"/>
        <request index="10" response="01111000011011111000000011100" foes="01111000011011111000000011100" cont="1"/>
        <request index="11" response="00000000000000000000000000000" foes="01100000011000000000000000000" cont="0"/>
        <request index="12" response="00000000000000000010000000000" foes="11100001111000000011111110000" cont="0"/>
        <request index="13" response="00000000000000000010000000000" foes="11100001111000000011111110000" cont="0"/>
        <request index="14" response="00000000000000000010000001100" foes="11100011111000000011111001111" cont="0"/>
        <request index="15" response="00000010000000000010000001100" foes="11100011111000000011111001111" cont="0"/>
        <request index="16" response="00000010000000000010000001100" foes="00011011111000000011100001100" cont="1"/>
        <request index="17" response="00000000000000000000000001100" foes="00011000000000000000000001100" cont="0"/>
        <request index="18" response="01100000000011111100000011100" foes="01111000000011111110000011100" cont="0"/>
        <request index="19" response="01100000000011111100000011100" foes="01111000000011111110000011100" cont="0"/>
        <request index="20" response="00000000000011111001100011100" foes="11111000000011111001111111100" cont="0"/>
        <request index="21" response="00000000000011111001100011100" foes="11111000000011111001111111100" cont="0"/>
        <request index="22" response="01100000000011100001111000010" foes="11111000000011100001111000010" cont="1"/>
        <request index="23" response="00000000000000000001100000010" foes="00000000000000000001100000010" cont="0"/>
        <request index="24" response="00000011111110000001100001110" foes="00000011111110000011100001110" cont="0"/>
        <request index="25" response="00000011111110000011100001110" foes="00000011111110000011100001110" cont="0"/>
        <request index="26" response="00000011100001111110000011110" foes="00000011111001111111100011110" cont="0"/>
        <request index="27" response="00000011100001111110000011110" foes="00000011111001111111100011110" cont="0"/>
        <request index="28" response="00000011100001111000011011110" foes="00000011100001111000011011110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="417.70" y="219.60" incLanes="B5B1_0 B5B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="413.14,202.44 402.79,209.96 403.65,211.76 403.55,212.39 403.10,212.84 402.30,213.11 401.14,213.20 401.14,226.00 403.10,226.36 403.55,226.81 403.65,227.44 403.40,228.25 402.79,229.24 413.14,236.76 416.61,231.04 418.68,225.32 419.38,219.60 418.68,213.88 416.61,208.16">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="258.15" y="439.20" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="273.06,429.56 262.71,422.04 261.26,423.42 260.63,423.52 260.07,423.23 259.56,422.54 259.12,421.47 246.95,425.43 247.21,427.40 246.92,427.97 246.35,428.26 245.51,428.27 244.38,428.00 240.42,440.17 246.93,441.70 253.01,441.90 258.67,440.80 263.89,438.37 268.69,434.63">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="355.32" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="13.77,366.52 17.73,354.35 15.97,353.40 15.68,352.84 15.78,352.21 16.28,351.52 17.16,350.76 9.64,340.41 7.84,341.27 7.21,341.17 6.76,340.72 6.49,339.92 6.40,338.76 -6.40,338.76 -5.84,345.42 -4.16,351.27 -1.36,356.31 2.57,360.53 7.61,363.93">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="0.00" y="83.88" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_8_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1" shape="-6.40,100.44 6.40,100.44 6.76,98.48 7.21,98.03 7.84,97.93 8.65,98.18 9.64,98.79 17.16,88.44 15.78,86.99 15.68,86.36 15.97,85.80 16.66,85.29 17.73,84.85 13.77,72.68 7.61,75.27 2.57,78.67 -1.36,82.89 -4.16,87.93 -5.84,93.78">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="258.15" y="0.00" incLanes="B1B5_0 B1B5_1 B4B5_0 B4B5_1 A1B5_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_3_0 :B5_3_1 :B5_8_0 :B5_6_0 :B5_7_0" shape="262.71,17.16 273.06,9.64 268.69,4.57 263.89,0.83 258.67,-1.60 253.01,-2.70 246.93,-2.50 240.42,-0.97 244.38,11.20 246.35,10.94 246.92,11.23 247.21,11.80 247.22,12.64 246.95,13.77 259.12,17.73 260.07,15.97 260.63,15.68 261.26,15.78 261.95,16.28">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>

    <junction id=":A1_29_0" type="internal" x="188.15" y="226.03" incLanes=":A1_4_0 B5A1_0 B5A1_1" intLanes=":A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_10_0 :A1_11_0 :A1_12_0 :A1_12_1 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_26_0 :A1_26_1 :A1_28_0"/>
    <junction id=":A1_30_0" type="internal" x="193.33" y="220.31" incLanes=":A1_10_0 B4A1_0 B4A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_12_0 :A1_12_1 :A1_14_0 :A1_14_1 :A1_16_0 :A1_17_0 :A1_18_0 :A1_18_1 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1"/>
    <junction id=":A1_31_0" type="internal" x="190.70" y="211.15" incLanes=":A1_16_0 B2A1_0 B2A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_8_0 :A1_8_1 :A1_10_0 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_22_0 :A1_23_0 :A1_24_0 :A1_24_1"/>
    <junction id=":A1_32_0" type="internal" x="179.96" y="213.28" incLanes=":A1_22_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_14_0 :A1_14_1 :A1_16_0 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1 :A1_28_0"/>
    <junction id=":B1_8_0" type="internal" x="413.05" y="215.38" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="260.73" y="433.47" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="6.24" y="356.00" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="1.28" y="90.03" incLanes=":B4_2_0 B5B4_0 B5B4_1" intLanes=":B4_4_0 :B4_6_0 :B4_6_1"/>
    <junction id=":B5_8_0" type="internal" x="252.70" y="3.12" incLanes=":B5_5_0 B1B5_0 B1B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_7_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_4_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="m"/>
    <connection from="A1B5" to="B5B1" fromLane="1" toLane="1" via=":B5_7_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="R" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_8_1" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="R" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_1" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_1" tl="A1" linkIndex="3" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_6_0" dir="R" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="1" toLane="1" via=":B1_6_1" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_0_1" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_24_0" tl="A1" linkIndex="24" dir="R" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="1" via=":A1_24_1" tl="A1" linkIndex="25" dir="R" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="0" via=":A1_26_0" tl="A1" linkIndex="26" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_26_1" tl="A1" linkIndex="27" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_28_0" tl="A1" linkIndex="28" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="R" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" dir="R" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_0_1" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="R" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_18_1" tl="A1" linkIndex="19" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="0" via=":A1_20_0" tl="A1" linkIndex="20" dir="s" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_20_1" tl="A1" linkIndex="21" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_22_0" tl="A1" linkIndex="22" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="R" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" dir="R" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" dir="L" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="1" toLane="1" via=":B5_3_1" dir="L" state="M"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_5_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="r" state="O"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="R" state="O"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_12_1" tl="A1" linkIndex="13" dir="R" state="O"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_14_1" tl="A1" linkIndex="15" dir="s" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_16_0" tl="A1" linkIndex="16" dir="l" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B5B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="L" state="M"/>
    <connection from="B5B1" to="B1A1" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_5_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_6_0" dir="R" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_6_1" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_29_0" dir="l" state="m"/>
    <connection from=":A1_29" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B5" fromLane="0" toLane="1" via=":A1_30_0" dir="l" state="m"/>
    <connection from=":A1_30" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_11" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_12" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_12" to="A1B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="1" via=":A1_31_0" dir="l" state="m"/>
    <connection from=":A1_31" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="1" via=":A1_32_0" dir="l" state="m"/>
    <connection from=":A1_32" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_23" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B2_2" to="B2A1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_5" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_5" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B5_5" to="B5A1" fromLane="0" toLane="1" via=":B5_8_0" dir="l" state="m"/>
    <connection from=":B5_8" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_6" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
