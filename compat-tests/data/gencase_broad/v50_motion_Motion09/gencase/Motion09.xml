<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:02">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.001">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="2" y="0.2" z="0.1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0.03" z="0.02" />
                        <size x="0.99" y="0.04" z="0.02" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0.99" y="0.02" z="0.02" />
                        <size x="0.02" y="0.06" z="0.02" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="2" y="0.1" z="0.02" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" finish="100" />
                <mvrotfile id="1" duration="9" next="2" anglesunits="degrees">
                    <file name="Motion09mov_deg.csv" />
                    <axisp1 x="1" y="1" z="0.03" />
                    <axisp2 x="1" y="-1" z="0.03" />
                </mvrotfile>
                <mvrotfile id="2" duration="9" anglesunits="radians">
                    <file name="Motion09mov_rad.csv" />
                    <axisp1 x="1" y="-1" z="0.03" />
                    <axisp2 x="1" y="1" z="0.03" />
                </mvrotfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="18" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="565153" nb="565153" nbf="486202" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="1.999" y="0.1" z="0.04" />
                </positions>
                <fixed count="486202" id="0-486201" mkcount="2" mkvalues="10,12" />
                <moving count="78951" id="486202-565152" mkcount="1" mkvalues="11" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="481881" />
            <fixed mkbound="2" mk="12" begin="481881" count="4321" />
            <moving mkbound="1" mk="11" begin="486202" count="78951" refmotion="0" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.001" units_comment="metres (m)" />
            <h value="0.0017320508076" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="0.000001" units_comment="kg" />
            <massfluid value="0.000001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="100" />
                <mvrotfile id="1" duration="9" next="2" anglesunits="degrees">
                    <file name="Motion09mov_deg.csv" />
                    <axisp1 x="1" y="1" z="0.03" />
                    <axisp2 x="1" y="-1" z="0.03" />
                </mvrotfile>
                <mvrotfile id="2" duration="9" anglesunits="radians">
                    <file name="Motion09mov_rad.csv" />
                    <axisp1 x="1" y="-1" z="0.03" />
                    <axisp2 x="1" y="1" z="0.03" />
                </mvrotfile>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion09__Actual.vtk" mk="10-12" mkbound="0-2" />
        </vtkout>
    </execution>
</case>
